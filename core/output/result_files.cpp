#include "output/result_files.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "output/atomic_files.h"
#include "output/display_units.h"
#include "output/strength_summary.h"
#include "tdsim/host/operation_slug.h"
#include "tdsim/host/version.h"

namespace tdsim::output {

namespace fs = std::filesystem;

std::string operation_slug(const std::string& name) { return tdsim::operation_slug(name); }

fs::path profile_csv_path(const fs::path& dir, const std::string& operation, const std::string& engine) {
  return dir / (operation_slug(operation) + "." + engine + ".csv");
}

fs::path series_csv_path(const fs::path& dir, const std::string& operation, const std::string& engine,
                         const std::string& series) {
  return dir / (operation_slug(operation) + "." + engine + "." + series + ".csv");
}

// Full precision, and NaN as an empty field (a value that does not exist, e.g. above a
// lock-up point), which spreadsheets and pandas read as missing.
static std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

static nlohmann::json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

std::string profile_csv_text(const Case& c, const RunRecord& record, UnitSystem units) {
  std::ostringstream out;
  const Profile& p = record.result.profile;
  std::vector<ShownColumn> columns;
  for (const char* name : {"md_m", "tvd_m", "north_m", "east_m", "inclination_deg", "azimuth_deg", "tension_N",
                           "torque_Nm", "side_force_N_per_m", "buckling"})
    columns.push_back(shown_column(name, units));
  for (const auto& col : p.extra_columns) columns.push_back(shown_column(col, units));
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i].header;
  out << "\n";
  constexpr double deg = 180.0 / M_PI;
  constexpr std::size_t kBuckling = 9, kExtra = 10;
  for (const auto& pt : p.points) {
    const WellPoint w = c.well.at(pt.md);
    const double values[kBuckling] = {pt.md,           w.position[2], w.position[0], w.position[1], w.inclination * deg,
                                      w.azimuth * deg, pt.tension,    pt.torque,     pt.side_force};
    for (std::size_t i = 0; i < kBuckling; ++i) out << (i ? "," : "") << csv_number(columns[i].unit.shown(values[i]));
    out << "," << buckling_state_name(pt.buckling);
    for (std::size_t i = 0; i < p.extra_columns.size(); ++i)
      out << "," << (i < pt.extra.size() ? csv_number(columns[kExtra + i].unit.shown(pt.extra[i])) : std::string());
    out << "\n";
  }
  return out.str();
}

void write_profile_csv(const fs::path& file, const Case& c, const RunRecord& record, UnitSystem units) {
  write_file_atomically(file, profile_csv_text(c, record, units));
}

std::string series_csv_text(const Series& s, UnitSystem units) {
  std::ostringstream out;
  std::vector<ShownColumn> columns;
  for (const auto& col : s.columns) columns.push_back(shown_column(col, units));
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i].header;
  out << "\n";
  for (const auto& row : s.rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      out << (i ? "," : "") << csv_number(i < columns.size() ? columns[i].unit.shown(row[i]) : row[i]);
    out << "\n";
  }
  return out.str();
}

static nlohmann::json plugin_use_json(const PluginUse& use) {
  nlohmann::json params = nlohmann::json::object();
  for (const ResolvedParameter& p : use.parameters) {
    switch (p.type) {
      case TDSIM_PARAM_BOOL: params[p.name] = p.number != 0.0; break;
      case TDSIM_PARAM_INTEGER: params[p.name] = static_cast<long long>(p.number); break;
      case TDSIM_PARAM_NUMBER: params[p.name] = json_number(p.number); break;
      default: params[p.name] = p.text; break;
    }
  }
  return {{"name", use.name}, {"version", use.version}, {"file", use.file.string()}, {"parameters", params}};
}

static nlohmann::json provenance_json(const Provenance& p) {
  nlohmann::json solvers = nlohmann::json::array();
  for (const PluginUse& s : p.linear_solvers) solvers.push_back(plugin_use_json(s));
  return {{"engine", plugin_use_json(p.engine)},
          {"friction", plugin_use_json(p.friction)},
          {"contact", plugin_use_json(p.contact)},
          {"linear_solvers", solvers}};
}

static nlohmann::json result_json(const RunRecord& r) {
  nlohmann::json j;
  j["operation"] = r.operation;
  j["type"] = std::string(operation_type_name(r.type));
  j["engine"] = r.engine;
  j["bit_depth_m"] = json_number(r.bit_depth);
  j["hook_load_N"] = json_number(r.result.hook_load);
  j["surface_torque_Nm"] = json_number(r.result.surface_torque);
  j["max_side_force_N_per_m"] = json_number(r.result.max_side_force);
  j["converged"] = r.result.converged;
  j["lockup"] = r.result.lockup;
  j["lockup_md_m"] = r.result.lockup ? json_number(r.result.lockup_md) : nlohmann::json(nullptr);
  j["wall_time_s"] = r.wall_time_s;
  if (!r.result.message.empty()) j["message"] = r.result.message;
  if (!r.result.buckled_intervals.empty()) {
    nlohmann::json intervals = nlohmann::json::array();
    for (const auto& b : r.result.buckled_intervals)
      intervals.push_back({{"top_md_m", json_number(b.top_md)},
                           {"bottom_md_m", json_number(b.bottom_md)},
                           {"state", buckling_state_name(b.state)},
                           {"pitch_m", json_number(b.pitch)},
                           {"turns", json_number(b.turns)}});
    j["buckled_intervals"] = intervals;
  }
  if (r.result.stability.computed)
    j["stability"] = {{"lowest_eigenvalue", json_number(r.result.stability.lowest_eigenvalue)},
                      {"perturbations", r.result.stability.perturbations},
                      {"message", r.result.stability.message}};
  add_strength_keys(j, r.strength);
  j["provenance"] = provenance_json(r.provenance);
  return j;
}

nlohmann::json summary_json(const Case& c, const std::vector<RunRecord>& records, UnitSystem csv_units) {
  nlohmann::json summary;
  summary["case"] = c.name;
  summary["tdsim_version"] = build_version();
  summary["case_file"] = c.source_file.string();
  summary["case_sha256"] = c.source_sha256;
  summary["overrides"] = c.overrides;
  // The numbers here stay SI (the keys name their units); this says the CSVs beside it
  // and the printed table are not.
  if (csv_units != UnitSystem::SI) summary["csv_units"] = unit_system_name(csv_units);
  summary["results"] = nlohmann::json::array();
  for (const auto& r : records) summary["results"].push_back(result_json(r));
  return summary;
}

void write_result_files(const fs::path& dir, const Case& c, const std::vector<RunRecord>& records, UnitSystem units) {
  ResultStaging staging(dir);  // atomic_files.h: nothing is in dir until commit
  for (const auto& r : records) {
    if (!r.result.profile.points.empty())
      staging.write(profile_csv_path({}, r.operation, r.engine).string(), profile_csv_text(c, r, units));
    for (const auto& s : r.result.series)
      staging.write(series_csv_path({}, r.operation, r.engine, s.name).string(), series_csv_text(s, units));
  }
  // summary.json last, naming the files of this run: its presence means the run finished
  // writing. Text that is not UTF-8 (an engine's message) is replaced, never a throw.
  nlohmann::json summary = summary_json(c, records, units);
  summary["files"] = staging.files();
  staging.commit("summary.json", summary.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

static std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  std::string s = o.str();
  // A value that rounds to zero is shown without its sign: "-0.000" kN*m on a trip out
  // (the multibody torque's rounding noise) reads as a reversed torque.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

void print_result_table(std::ostream& out, const Case& c, const std::vector<RunRecord>& records, UnitSystem units) {
  std::size_t wop = 9, wen = 6;
  for (const auto& r : records) {
    wop = std::max(wop, r.operation.size());
    wen = std::max(wen, r.engine.size());
  }
  const ShownUnit length = table_length(units), force = table_force(units), moment = table_moment(units),
                  side = table_force_per_length(units);
  const std::string h_md = "bit md " + length.symbol, h_hook = "hook load " + force.symbol,
                    h_torque = "torque " + moment.symbol, h_side = "max side " + side.symbol;
  auto width = [](std::size_t least, const std::string& header) {
    return static_cast<int>(std::max(least, header.size()));
  };
  const int w_md = width(10, h_md), w_hook = width(13, h_hook), w_torque = width(14, h_torque),
            w_side = width(15, h_side);
  out << "case " << c.name << "\n";
  out << std::left << std::setw(static_cast<int>(wop)) << "operation"
      << "  " << std::setw(static_cast<int>(wen)) << "engine" << std::right << "  " << std::setw(w_md) << h_md << "  "
      << std::setw(w_hook) << h_hook << "  " << std::setw(w_torque) << h_torque << "  " << std::setw(w_side) << h_side
      << "  " << std::setw(9) << "time s"
      << "  notes\n";
  for (const auto& r : records) {
    std::string notes;
    if (r.result.lockup)
      notes += "LOCK-UP at md " + fixed(length.shown(r.result.lockup_md), 1) + " " + length.symbol + "; ";
    if (!r.result.converged) notes += "NOT CONVERGED; ";
    notes += strength_note(r.strength, units);
    if (!r.result.message.empty()) notes += r.result.message;
    out << std::left << std::setw(static_cast<int>(wop)) << r.operation << "  " << std::setw(static_cast<int>(wen))
        << r.engine << std::right << "  " << std::setw(w_md) << fixed(length.shown(r.bit_depth), 1) << "  "
        << std::setw(w_hook) << fixed(force.shown(r.result.hook_load), 2) << "  " << std::setw(w_torque)
        << fixed(moment.shown(r.result.surface_torque), 3) << "  " << std::setw(w_side)
        << fixed(side.shown(r.result.max_side_force), 1) << "  " << std::setw(9) << fixed(r.wall_time_s, 3) << "  "
        << notes << "\n";
  }
}

}  // namespace tdsim::output
