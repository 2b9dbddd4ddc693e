#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>

#include "core/boxed.h"

namespace tg {
namespace {

TEST(Boxed, EmptyUntilGivenAValue) {
  Boxed<std::string> box;
  EXPECT_FALSE(box.has_value());
  EXPECT_FALSE(box);
  box = std::string("grasp");
  ASSERT_TRUE(box.has_value());
  EXPECT_EQ(*box, "grasp");
  EXPECT_EQ(box->size(), 5u);
  box.reset();
  EXPECT_FALSE(box);
  box = std::nullopt;
  EXPECT_FALSE(box);
}

TEST(Boxed, ACopyHasAValueOfItsOwn) {
  Boxed<std::string> original(std::string("thumb"));
  Boxed<std::string> copy = original;
  *copy += " and index";
  EXPECT_EQ(*original, "thumb");
  EXPECT_EQ(*copy, "thumb and index");
  copy = original;
  EXPECT_EQ(*copy, "thumb");
  EXPECT_NE(&*copy, &*original);
  const Boxed<std::string> empty;
  copy = empty;
  EXPECT_FALSE(copy);
  // Assigned to itself (through a reference), a box keeps its value.
  const Boxed<std::string>& same = original;
  original = same;
  EXPECT_EQ(*original, "thumb");
}

TEST(Boxed, AMoveTakesTheValue) {
  Boxed<std::string> source(std::string("middle"));
  Boxed<std::string> target = std::move(source);
  EXPECT_EQ(*target, "middle");
  Boxed<std::string> other;
  other = std::move(target);
  EXPECT_EQ(*other, "middle");
}

}  // namespace
}  // namespace tg
