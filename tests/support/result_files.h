// Reading what the program writes (docs/CASE-FORMAT.md, "Result files"), for the tests that
// drive it: summary.json, the per-operation CSVs and their names. Written from the format's
// text, not from the program's code, so that the tests check the contract.
#pragma once

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tdsim::testing {

inline nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return nlohmann::json::parse(in);
}

// The operation's slug in the CSV names: lower case, each run of non-alphanumeric
// characters one '-', none at either end ("trip out" -> "trip-out").
inline std::string slug(const std::string& name) {
  std::string s;
  bool dash = false;
  for (unsigned char ch : name) {
    if (std::isalnum(ch)) {
      if (dash && !s.empty()) s += '-';
      s += static_cast<char>(std::tolower(ch));
      dash = false;
    } else {
      dash = true;
    }
  }
  return s;
}

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

// A CSV with a header line, cells as text.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(rows.at(row).at(column(name))); }
};

inline Table read_csv(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv.string());
  Table t;
  std::string line;
  std::getline(in, line);
  t.columns = split_csv_line(line);
  while (std::getline(in, line))
    if (!line.empty() && line != "\r") t.rows.push_back(split_csv_line(line));
  return t;
}

}  // namespace tdsim::testing
