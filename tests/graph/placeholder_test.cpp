#include <gtest/gtest.h>
TEST(GraphPlaceholder, Builds) { SUCCEED(); }
