// The TOML guard (cosim/src/toml_where.h): toml++ 3.3.0 reaches TOML_UNREACHABLE on a bare character in
// U+FB26-U+FEFE where a key belongs (found by the fuzzer, docs/testing.md); every TOML text of ours,
// scenario and sweep files and --set values, is refused with the line before toml++ sees it.

#include "cosim/scenario.h"
#include "cosim/sweep.h"

#include "test_support.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

using namespace testing;

template <class Error, class Load>
std::string error_of(Load load) {
  try {
    load();
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

void expect_contains(const std::string& text, const std::vector<std::string>& phrases) {
  for (const std::string& phrase : phrases) EXPECT_NE(text.find(phrase), std::string::npos) << "want '" << phrase << "' in:\n" << text;
}

// U+FB30 (HEBREW LETTER ALEF WITH DAGESH) is "\xEF\xAC\xB0" in UTF-8; U+FEFE "\xEF\xBB\xBE".
TEST(TomlGuard, ABareCharacterWhereAKeyBelongsIsASyntaxErrorWithItsLineNotACrash) {
  const auto dir = fresh_dir("toml-guard");
  for (const char* bare : {"\xEF\xAC\xA6", "\xEF\xAC\xB0", "\xEF\xBB\xBE", "\xC3\xA9"}) {
    const auto file = write_file(dir, "s.toml", std::string("[run]\n") + bare + " = 1\n");
    expect_contains(error_of<ScenarioError>([&] { (void)load_scenario(file); }),
                    {"s.toml:2:1: TOML syntax error:", "outside a string or comment"});
    const auto sweep = write_file(dir, "w.sweep.toml", std::string("base = \"x.toml\"\n[set]\n\"a\" = 1 ") + bare + "\n");
    expect_contains(error_of<SweepError>([&] { (void)load_sweep(sweep); }), {"w.sweep.toml:3:9: TOML syntax error:"});
  }
  const auto file = write_file(dir, "u.toml", "[run]\n\xEF\xAC\xB0 = 1\n");
  expect_contains(error_of<ScenarioError>([&] { (void)load_scenario(file); }), {"U+FB30"});
}

TEST(TomlGuard, NonAsciiInStringsAndCommentsIsStillRead) {
  const auto dir = fresh_dir("toml-guard-strings");
  // Strings of each kind, ending in quotes and escapes that a naive scan would misread, then a bare
  // character the scan must still see after them.
  const std::string strings = "# caf\xC3\xA9 \xEF\xAC\xB0\n[run]\n"
                              "a = \"\\\"\xEF\xAC\xB0\\\\\"\nb = '\xEF\xAC\xB0'\nc = \"\"\"x\n\xEF\xAC\xB0\"\"\"\"\"\n"
                              "d = '''\xEF\xAC\xB0\n'''''\ne = \"\"\n";
  const auto good = write_file(dir, "good.toml", strings);
  const std::string error = error_of<ScenarioError>([&] { (void)load_scenario(good); });
  EXPECT_EQ(error.find("TOML syntax error"), std::string::npos) << error;  // refused for its keys, not its text
  const auto bad = write_file(dir, "bad.toml", strings + "\xEF\xAC\xB0 = 2\n");
  expect_contains(error_of<ScenarioError>([&] { (void)load_scenario(bad); }), {"bad.toml:10:1: TOML syntax error:"});
  const auto bom = write_file(dir, "bom.toml", "\xEF\xBB\xBF[run]\n");
  const std::string bom_error = error_of<ScenarioError>([&] { (void)load_scenario(bom); });
  EXPECT_EQ(bom_error.find("TOML syntax error"), std::string::npos) << bom_error;
}

TEST(TomlGuard, ASetValueWithTheCharacterIsNoTomlNotACrash) {
  const auto scenario = fixture("scenarios/walk.toml");
  expect_contains(error_of<ScenarioError>([&] { (void)load_scenario(scenario, {"run.duration_s=\xEF\xAC\xB0"}); }),
                  {"run.duration_s"});
  expect_contains(error_of<ScenarioError>([&] { (void)load_scenario(scenario, {"failures.0.time_s=\xEF\xAC\xB0"}); }),
                  {"must be a number"});
}

}  // namespace
}  // namespace cosim
