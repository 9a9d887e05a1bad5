#include <gtest/gtest.h>

#include "sinew/runtime/skeleton.hpp"

namespace sinew {
namespace {

TEST(Skeleton, RejectsChildBeforeParent) {
  auto s = Skeleton::create({kNoJoint, 2, 0}, {"a", "b", "c"}, std::vector<Transform>(3));
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("joint 1 ('b')"), std::string::npos) << s.error().message;
}

TEST(Skeleton, RejectsSelfParentAndMismatchedArrays) {
  EXPECT_FALSE(Skeleton::create({0}, {"a"}, std::vector<Transform>(1)));
  auto s = Skeleton::create({kNoJoint, 0}, {"a"}, std::vector<Transform>(2));
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("differ in length"), std::string::npos);
}

TEST(Skeleton, ChildrenRootsAndLookup) {
  // 0 has children 1, 2, 3; 2 has child 5; 4 is a second root.
  auto s = Skeleton::create({kNoJoint, 0, 0, 0, kNoJoint, 2}, {"hip", "l", "spine", "r", "prop", "head"},
                            std::vector<Transform>(6));
  ASSERT_TRUE(s) << s.error().message;
  const auto kids = s->children(0);
  ASSERT_EQ(kids.size(), 3u);
  EXPECT_EQ(kids[0], 1);
  EXPECT_EQ(kids[1], 2);
  EXPECT_EQ(kids[2], 3);
  ASSERT_EQ(s->children(2).size(), 1u);
  EXPECT_EQ(s->children(2)[0], 5);
  EXPECT_TRUE(s->children(5).empty());
  ASSERT_EQ(s->roots().size(), 2u);
  EXPECT_EQ(s->roots()[1], 4);
  EXPECT_EQ(s->find("head"), 5);
  EXPECT_EQ(s->find("tail"), kNoJoint);
}

TEST(Skeleton, DuplicateAndEmptyNamesAreAllowed) {
  auto s = Skeleton::create({kNoJoint, 0, 0}, {"", "x", "x"}, std::vector<Transform>(3));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->find("x"), 1);
}

}  // namespace
}  // namespace sinew
