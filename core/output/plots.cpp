#include "output/plots.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "output/result_files.h"

namespace tdsim::output {

namespace fs = std::filesystem;

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else
      out.push_back(c);
  }
  return out + "'";
}

void run_gnuplot(const std::string& script) {
  FILE* pipe = popen("gnuplot 2>&1", "w");
  if (!pipe) throw std::runtime_error("--plot: cannot start gnuplot (install the gnuplot-nox package)");
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  if (status != 0)
    throw std::runtime_error("--plot: gnuplot failed (status " + std::to_string(status) +
                             "); is the gnuplot-nox package installed?");
}

std::vector<fs::path> write_plots(const fs::path& dir, const std::vector<RunRecord>& records, UnitSystem units) {
  std::vector<fs::path> made;
  // Operations in the order of the run, each with its engines.
  std::vector<std::string> operations;
  std::map<std::string, std::vector<const RunRecord*>> by_op;
  for (const auto& r : records) {
    if (!by_op.count(r.operation)) operations.push_back(r.operation);
    by_op[r.operation].push_back(&r);
  }
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo noenhanced size 1100,1400 font 'Sans,11'\n"
        "set grid\nset key outside right top\n";
  for (const auto& op : operations) {
    std::vector<const RunRecord*> with_profile;
    for (const auto* r : by_op[op])
      if (!r->result.profile.points.empty()) with_profile.push_back(r);
    if (with_profile.empty()) continue;
    const fs::path png = dir / (operation_slug(op) + ".png");
    gp << "set output " << gnuplot_quote(png.string()) << "\n";
    gp << "set multiplot layout 3,1 title " << gnuplot_quote(op + ": profiles along measured depth") << "\n";
    // The CSVs hold N, N*m, N/m (scaled here to the table's kN, kN*m) or already the
    // field units (shown as they are).
    struct Panel {
      int column;
      std::string label;
      double scale;
    };
    const bool field = units == UnitSystem::Field;
    const Panel panels[] = {{7, "tension (" + table_force(units).symbol + ")", field ? 1.0 : 1e-3},
                            {8, "torque (" + table_moment(units).symbol + ")", field ? 1.0 : 1e-3},
                            {9, "side force (" + table_force_per_length(units).symbol + ")", 1.0}};
    for (const auto& panel : panels) {
      gp << "set xlabel 'measured depth (" << table_length(units).symbol << ")'\nset ylabel "
         << gnuplot_quote(panel.label) << "\nplot ";
      for (std::size_t i = 0; i < with_profile.size(); ++i) {
        const auto* r = with_profile[i];
        gp << (i ? ", " : "") << gnuplot_quote(profile_csv_path(dir, r->operation, r->engine).string())
           << " every ::1 using 1:($" << panel.column << "*" << panel.scale << ") with lines lw 2 title "
           << gnuplot_quote(r->engine);
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
    made.push_back(png);
  }
  gp << "set terminal pngcairo noenhanced size 1100,700 font 'Sans,11'\n";
  for (const auto& r : records) {
    for (const auto& s : r.result.series) {
      // One row is no history to draw (three-step's integration confirming rest in a
      // single step): gnuplot would only warn of an empty range.
      if (s.columns.size() < 2 || s.rows.size() < 2) continue;
      const fs::path png = dir / (operation_slug(r.operation) + "." + r.engine + "." + s.name + ".png");
      // An energy falls over decades: a log axis, where there is something positive to
      // draw on one (a static solve's history has no kinetic energy at all).
      bool positive = false;
      for (const auto& row : s.rows) positive = positive || (row.size() > 1 && row[1] > 0.0);
      const bool energy = s.name == "kinetic-energy" && positive;
      gp << "set output " << gnuplot_quote(png.string()) << "\n";
      gp << "set title " << gnuplot_quote(r.operation + " | " + r.engine + " | " + s.name) << "\n";
      gp << "set xlabel " << gnuplot_quote(shown_column(s.columns[0], units).header) << "\nset ylabel "
         << gnuplot_quote(shown_column(s.columns[1], units).header) << "\n";
      gp << (energy ? "set logscale y\n" : "unset logscale y\n");
      gp << "plot " << gnuplot_quote(series_csv_path(dir, r.operation, r.engine, s.name).string())
         << " every ::1 using 1:2 with lines lw 2 title " << gnuplot_quote(shown_column(s.columns[1], units).header)
         << "\n";
      gp << "unset logscale y\nunset title\n";
      made.push_back(png);
    }
  }
  if (!made.empty()) run_gnuplot(gp.str());
  for (auto& png : write_utilisation_plots(dir, records, units)) made.push_back(png);
  for (auto& png : write_buckled_string_plots(dir, records)) made.push_back(png);
  return made;
}

}  // namespace tdsim::output
