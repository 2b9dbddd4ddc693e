#include "core/forked.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace tg {
namespace {

// Every piece runs in a process of its own (not the caller's), and the
// answers come back in the order of the pieces, whatever the batch size.
TEST(RunForked, RunsEachPieceInAChildAndGivesTheAnswersInOrder) {
  const std::string caller = std::to_string(::getpid());
  for (std::size_t at_once : {2u, 3u, 8u}) {
    const auto answers = run_forked(7, at_once, [](std::size_t i) {
      return std::to_string(i * i) + " " + std::to_string(::getpid());
    });
    ASSERT_EQ(answers.size(), 7u);
    for (std::size_t i = 0; i < answers.size(); ++i) {
      ASSERT_TRUE(answers[i].has_value()) << "piece " << i << ", " << at_once << " at once";
      const std::size_t space = answers[i]->find(' ');
      EXPECT_EQ(answers[i]->substr(0, space), std::to_string(i * i));
      EXPECT_NE(answers[i]->substr(space + 1), caller) << "piece " << i << " ran in the caller";
    }
  }
}

// A child sees the caller's memory as it was, and what it changes stays in
// the child.
TEST(RunForked, AChildWorksOnACopyOfTheCaller) {
  int counter = 41;
  const auto answers = run_forked(2, 2, [&counter](std::size_t) { return std::to_string(++counter); });
  EXPECT_EQ(answers[0], std::string("42"));
  EXPECT_EQ(answers[1], std::string("42"));
  EXPECT_EQ(counter, 41);
}

// A piece that throws has no answer (the caller runs it in place, where the
// error surfaces as it would have); the others are unaffected. An answer
// may be empty, or larger than a pipe's buffer.
TEST(RunForked, APieceThatThrowsHasNoAnswerAndTheOthersDo) {
  const auto answers = run_forked(3, 3, [](std::size_t i) -> std::string {
    if (i == 1) throw std::runtime_error("piece 1 fails");
    return i == 0 ? std::string() : std::string(200000, 'x');
  });
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_EQ(answers[0], std::string());
  EXPECT_FALSE(answers[1].has_value());
  ASSERT_TRUE(answers[2].has_value());
  EXPECT_EQ(answers[2]->size(), 200000u);
}

// One at a time: nothing is started, every answer is missing, the caller
// runs the pieces itself.
TEST(RunForked, OneAtATimeStartsNoChild) {
  bool ran = false;
  const auto answers = run_forked(3, 1, [&ran](std::size_t) {
    ran = true;
    return std::string("answer");
  });
  ASSERT_EQ(answers.size(), 3u);
  for (const auto& answer : answers) EXPECT_FALSE(answer.has_value());
  EXPECT_FALSE(ran);
}

}  // namespace
}  // namespace tg
