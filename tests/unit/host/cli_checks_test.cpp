#include "host/cli_checks.hpp"

#include <gtest/gtest.h>

#include <ostream>

namespace forehand::host {
namespace {

using mission::Limits;

struct CliCase {
  const char* text;
  Limits lim;
  bool whole;
  const char* message;  // "" = accepted
};

void PrintTo(const CliCase& c, std::ostream* os) { *os << "'" << c.text << "'"; }

class CliNumberChecks : public ::testing::TestWithParam<CliCase> {};

TEST_P(CliNumberChecks, PlainMessage) {
  const CliCase& c = GetParam();
  CLI::Validator v = c.whole ? whole_number_in(c.lim) : number_in(c.lim);
  std::string text = c.text;
  EXPECT_EQ(v(text), c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Table, CliNumberChecks,
    ::testing::Values(CliCase{"600", Limits::above(0), false, ""}, CliCase{"+2.5", Limits::above(0), false, ""},
                      CliCase{"1e3", Limits::above(0), false, ""},
                      CliCase{"nan", Limits::above(0), false, "'nan' is not a finite number"},
                      CliCase{"-inf", Limits::any(), false, "'-inf' is not a finite number"},
                      CliCase{"1e400", Limits::above(0), false, "'1e400' is not a finite number"},
                      CliCase{"abc", Limits::above(0), false, "'abc' is not a number"},
                      CliCase{"60abc", Limits::above(0), false, "'60abc' is not a number"},
                      CliCase{"", Limits::above(0), false, "'' is not a number"},
                      CliCase{"0", Limits::above(0), false, "0 is out of range; allowed: a number > 0"},
                      CliCase{"1e300", Limits::between(0.01, 1000), false,
                              "1e+300 is out of range; allowed: a number in [0.01, 1000]"},
                      CliCase{"7", Limits::between(0, 2147483647), true, ""},
                      CliCase{"1.5", Limits::between(0, 2147483647), true, "'1.5' is not a whole number"},
                      CliCase{"99999999999", Limits::between(0, 2147483647), true,
                              "99999999999 is out of range; allowed: a whole number in [0, 2147483647]"},
                      CliCase{"0", Limits::between(1, 256), true, "0 is out of range; allowed: a whole number in [1, 256]"}));

}  // namespace
}  // namespace forehand::host
