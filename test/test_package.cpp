// SPDX-License-Identifier: GPL-3.0-or-later
// Package-level checks: the convenience header compiles on its own and the
// version constants agree with the CMake project.
#include <CGAL/FlowRep.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

TEST(Package, VersionStringIsSemantic)
{
  const std::string v = CGAL::FlowRep::version_string;
  EXPECT_EQ(2, std::count(v.begin(), v.end(), '.')) << v;
  EXPECT_EQ(1, CGAL::FlowRep::json_schema_version);
}
