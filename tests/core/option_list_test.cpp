#include "core/option_list.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/tool.h"
#include "support/run_tool.h"

namespace tg {
namespace {

using testing::ToolRun;

enum class Shape { sphere, box };

struct InnerOptions {
  double time_limit = 1.0;
  int rounds = 5;
};

struct DemoOptions {
  int max_attempts = 5;
  double radius = 0.01;
  bool fallback = false;
  bool plan = true;
  bool gaps = true;
  std::string mode = "fast";
  Shape shape = Shape::sphere;
  double hidden = 0.5;
  InnerOptions inner;
};

void declare_options(OptionList& list, DemoOptions& o) {
  list.add("--max-attempts", o.max_attempts, "most attempts").at_least(1);  // key "max_attempts"
  list.add("--radius", "radius", o.radius, "search radius (m)").positive();
  list.add("--fallback", o.fallback, "try the next").flag();
  list.add("--plan", o.plan, "plan first (true/false)");
  list.add("--no-gaps", "gaps", o.gaps, "no gap sources").negated_flag();
  list.add("--mode", o.mode, "fast or slow").one_of({"fast", "slow"});
  list.add_choice("--shape", "shape", o.shape, {{"sphere", Shape::sphere}, {"box", Shape::box}}, "the shape");
  list.add("", "hidden", o.hidden, "not on the command line").range(0.0, 1.0, false, true);
  OptionList& inner = list.group("inner");
  inner.add("--time-limit", o.inner.time_limit, "s").range(0.0, 3600.0, true);
  inner.add("--rounds", "rounds", o.inner.rounds, "not serialised").non_negative().not_serialised();
}

// Parses `arguments` with a tool holding the demo options' list; returns the
// status and stderr.
class OptionListTest : public ::testing::Test {
 protected:
  ToolRun parse(std::vector<std::string> arguments, const std::function<void()>& work = [] {}) {
    declare_options(list, options);
    list.add_to(tool);
    return testing::run_tool(tool, std::move(arguments), [&] {
      list.check();
      work();
      return 0;
    });
  }

  Tool tool{"demo", "A tool for tests."};
  DemoOptions options;
  OptionList list{"demo options"};
};

TEST_F(OptionListTest, RegistersEveryCommandLineOptionAndSetsTheFields) {
  const ToolRun parsed = parse({"--max-attempts", "3", "--radius", "0.5", "--fallback", "--plan", "false", "--no-gaps",
                                "--mode", "slow", "--shape", "box", "--time-limit", "2", "--rounds", "7"});
  ASSERT_EQ(parsed.status, 0) << parsed.err;
  EXPECT_EQ(options.max_attempts, 3);
  EXPECT_DOUBLE_EQ(options.radius, 0.5);
  EXPECT_TRUE(options.fallback);
  EXPECT_FALSE(options.plan);
  EXPECT_FALSE(options.gaps);
  EXPECT_EQ(options.mode, "slow");
  EXPECT_EQ(options.shape, Shape::box);
  EXPECT_DOUBLE_EQ(options.inner.time_limit, 2.0);
  EXPECT_EQ(options.inner.rounds, 7);
  EXPECT_EQ(tool.app().get_option_no_throw("--hidden"), nullptr);
}

TEST_F(OptionListTest, ToolRecordsTheOptionsAsBeforeWithNegatedFlagsAsFlags) {
  Json recorded;
  const ToolRun parsed = parse({"--radius", "0.25"}, [&] { recorded = tool.resolved_options(); });
  ASSERT_EQ(parsed.status, 0) << parsed.err;
  EXPECT_EQ(recorded["radius"], Json(0.25));
  EXPECT_EQ(recorded["max-attempts"], Json(5));
  EXPECT_EQ(recorded["fallback"], Json(false));
  EXPECT_EQ(recorded["plan"], Json(true));
  EXPECT_EQ(recorded["no-gaps"], Json(false));
  EXPECT_EQ(recorded["shape"], Json("sphere"));
  EXPECT_EQ(recorded["mode"], Json("fast"));
}

// A flag turned on by a --params file can be turned off on the command
// line as --NAME=false, and its help says so.
TEST_F(OptionListTest, AFlagIsTurnedOffAsNameEqualsFalseAndItsHelpSaysSo) {
  options.fallback = true;
  const ToolRun parsed = parse({"--fallback=false"});
  ASSERT_EQ(parsed.status, 0) << parsed.err;
  EXPECT_FALSE(options.fallback);
  const CLI::Option* fallback = tool.app().get_option_no_throw("--fallback");
  ASSERT_NE(fallback, nullptr);
  EXPECT_NE(fallback->get_description().find("--fallback=false turns it off"), std::string::npos)
      << fallback->get_description();
}

TEST_F(OptionListTest, ToJsonHasEveryKeyedFieldWithGroupsNested) {
  declare_options(list, options);
  options.shape = Shape::box;
  const Json json = list.to_json();
  const Json expected = {{"max_attempts", 5}, {"radius", 0.01}, {"fallback", false}, {"plan", true},
                         {"gaps", true},      {"mode", "fast"},  {"shape", "box"},    {"hidden", 0.5},
                         {"inner", {{"time_limit", 1.0}}}};
  EXPECT_EQ(json, expected);
}

TEST(KeyOfOption, IsTheLongNameWithoutDashesAndWithUnderscores) {
  EXPECT_EQ(key_of_option("--max-attempts"), "max_attempts");
  EXPECT_EQ(key_of_option("--radius"), "radius");
  EXPECT_EQ(key_of_option("-n,--count"), "count");
  EXPECT_EQ(key_of_option("--isolated-charges-until-neighbour"), "isolated_charges_until_neighbour");
}

TEST_F(OptionListTest, FailingCheckNamesTheOptionAsTyped) {
  const ToolRun parsed = parse({"--max-attempts", "0"});
  EXPECT_EQ(parsed.status, 2);
  EXPECT_EQ(parsed.err, "demo: error: option --max-attempts: must be >= 1, got 0\n");
}

TEST_F(OptionListTest, RangeAndNestedChecksNameTheOption) {
  EXPECT_EQ(parse({"--time-limit", "0"}).err, "demo: error: option --time-limit: must be in (0, 3600], got 0\n");
}

TEST_F(OptionListTest, TextAndChoiceOptionsRefuseUnknownNames) {
  EXPECT_EQ(parse({"--mode", "medium"}).err, "demo: error: option --mode: must be one of fast, slow, got medium\n");
}

TEST_F(OptionListTest, ChoiceRefusesAnUnknownNameWhileParsing) {
  const ToolRun parsed = parse({"--shape", "cone"});
  EXPECT_EQ(parsed.status, 2);
  EXPECT_EQ(parsed.err, "demo: error: option --shape: must be one of sphere, box, got cone\n");
}

TEST_F(OptionListTest, CheckOfAFieldOffTheCommandLineNamesOwnerAndKey) {
  declare_options(list, options);
  options.hidden = 1.0;
  try {
    list.check();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "demo options: hidden must be in [0, 1), got 1");
  }
  options.hidden = 0.5;
  options.radius = std::nan("");
  EXPECT_THROW(list.check(), InputError);  // a numeric check requires a finite value
}

TEST_F(OptionListTest, GivenIsTrueOnlyForOptionsOnTheCommandLineOrInParams) {
  bool radius_given = true, attempts_given = false, time_given = false;
  const ToolRun parsed = parse({"--max-attempts", "2", "--time-limit", "3"}, [&] {
    radius_given = list.given("radius");
    attempts_given = list.given("max_attempts");
    time_given = list.given("inner.time_limit");
  });
  ASSERT_EQ(parsed.status, 0) << parsed.err;
  EXPECT_FALSE(radius_given);
  EXPECT_TRUE(attempts_given);
  EXPECT_TRUE(time_given);
  EXPECT_FALSE(list.given("hidden"));
  EXPECT_FALSE(list.given("no_such_key"));
}

TEST_F(OptionListTest, PresetSetsOnlyTheOptionsNotGivenAndTheRecordShowsThem) {
  Json recorded;
  std::vector<std::string> set;
  const ToolRun parsed = parse({"--radius", "0.2"}, [&] {
    set = list.apply_preset({{"radius", 0.3}, {"plan", false}, {"inner.time_limit", 9.0}});
    recorded = tool.resolved_options();
    list.record_values(recorded, set);
  });
  ASSERT_EQ(parsed.status, 0) << parsed.err;
  EXPECT_DOUBLE_EQ(options.radius, 0.2);  // given: kept
  EXPECT_FALSE(options.plan);
  EXPECT_DOUBLE_EQ(options.inner.time_limit, 9.0);
  EXPECT_EQ(set, (std::vector<std::string>{"inner.time_limit", "plan"}));
  EXPECT_EQ(recorded["plan"], Json(false));
  EXPECT_EQ(recorded["time-limit"], Json(9.0));
  EXPECT_EQ(recorded["radius"], Json(0.2));
}

TEST_F(OptionListTest, PresetRefusesUnknownKeysAndMistypedValues) {
  declare_options(list, options);
  EXPECT_THROW(list.apply_preset({{"no_such_key", 1}}), InputError);
  EXPECT_THROW(list.apply_preset({{"max_attempts", "three"}}), InputError);
  EXPECT_THROW(list.apply_preset({{"max_attempts", 2.5}}), InputError);
}

TEST(ToolAddOptions, ChecksTheDeclaredOptionsBeforeTheWork) {
  Tool tool{"demo", "A tool for tests."};
  DemoOptions options;
  const OptionList& list = add_declared(tool, options, "demo options");
  std::string argument0 = "demo", argument1 = "--max-attempts", argument2 = "0";
  char* argv[] = {argument0.data(), argument1.data(), argument2.data()};
  bool worked = false;
  ::testing::internal::CaptureStderr();
  const int status = tool.run(3, argv, [&] {
    worked = true;
    return 0;
  });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 2);
  EXPECT_FALSE(worked);
  EXPECT_EQ(err, "demo: error: option --max-attempts: must be >= 1, got 0\n");
  EXPECT_TRUE(list.given("max_attempts"));
}

}  // namespace
}  // namespace tg
