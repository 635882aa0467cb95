#include <polyblend/Compatible_hierarchy_2.h>
#include <gtest/gtest.h>
TEST(Smoke, Builds) { SUCCEED(); }
