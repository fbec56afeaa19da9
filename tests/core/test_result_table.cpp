// The table `tdsim run` prints (core/output/result_files.h): the figures as an engineer
// reads them.
#include <gtest/gtest.h>

#include <sstream>

#include "output/result_files.h"

namespace {

tdsim::RunRecord record(double hook_load, double torque) {
  tdsim::RunRecord r;
  r.operation = "trip out";
  r.engine = "multibody";
  r.bit_depth = 1000.0;
  r.result.hook_load = hook_load;
  r.result.surface_torque = torque;
  r.result.max_side_force = 10.0;
  r.result.converged = true;
  return r;
}

std::string table(const std::vector<tdsim::RunRecord>& records) {
  const tdsim::Case c;  // (its name heads the table; empty here)
  std::ostringstream out;
  tdsim::output::print_result_table(out, c, records);
  return out.str();
}

TEST(ResultTable, ValuesThatRoundToZeroHaveNoSign) {
  const std::string t = table({record(911810.0, -2e-7)});  // torque -2e-10 kN*m
  EXPECT_EQ(t.find("-0.000"), std::string::npos) << t;
  EXPECT_NE(t.find(" 0.000"), std::string::npos) << t;
  EXPECT_NE(t.find("911.81"), std::string::npos) << t;
}

TEST(ResultTable, NegativeValuesKeepTheirSign) {
  const std::string t = table({record(-12345.0, -1500.0)});  // a string pushed down: -12.35 kN
  EXPECT_NE(t.find("-12.35"), std::string::npos) << t;
  EXPECT_NE(t.find("-1.500"), std::string::npos) << t;
}

}  // namespace
