// The shared small helpers of src/core: edge keys, union-find, polyline lengths, 2D vectors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <unordered_set>

#include "core/edge_key.h"
#include "core/huge_pages.h"
#include "core/number_text.h"
#include "core/polyline.h"
#include "core/types.h"
#include "core/union_find.h"

namespace qc {
namespace {

TEST(EdgeKey, BothDirectionsOfAnEdgeGiveOneKeyAndOtherEdgesOthers) {
  EXPECT_EQ(edge_key(7, 3), EdgeKey(3, 7));
  EXPECT_EQ(edge_key(3, 7), edge_key(7, 3));
  EXPECT_EQ(packed_edge_key(3, 7), packed_edge_key(7, 3));
  std::set<EdgeKey> keys;
  std::unordered_set<std::uint64_t> packed;
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 20; ++b)
      if (a != b) keys.insert(edge_key(a, b)), packed.insert(packed_edge_key(a, b));
  EXPECT_EQ(keys.size(), 190u);  // 20 choose 2
  EXPECT_EQ(packed.size(), 190u);
  EXPECT_NE(packed_edge_key(0, 1 << 20), packed_edge_key(1, 0));
}

TEST(UnionFind, JoinsSetsAndNamesEachByItsSmallestMember) {
  UnionFind uf(10);
  EXPECT_EQ(uf.unite(9, 4), 4);
  EXPECT_EQ(uf.unite(4, 7), 4);
  EXPECT_EQ(uf.unite(2, 3), 2);
  EXPECT_EQ(uf.unite(7, 3), 2);
  for (int x : {2, 3, 4, 7, 9}) EXPECT_EQ(uf.find(x), 2) << x;
  for (int x : {0, 1, 5, 6, 8}) EXPECT_EQ(uf.find(x), x) << x;
  EXPECT_EQ(uf.unite(9, 2), 2);  // already joined
  const int e = uf.add();
  EXPECT_EQ(e, 10);
  EXPECT_EQ(uf.size(), 11);
  EXPECT_EQ(uf.find(e), e);
  EXPECT_EQ(uf.unite(e, 0), 0);
  EXPECT_EQ(uf.find(10), 0);
}

TEST(UnionFind, LongChainsFlattenAndKeepTheirRoot) {
  const int n = 100000;
  UnionFind uf(n);
  for (int i = n - 1; i > 0; --i) uf.unite(i, i - 1);
  EXPECT_EQ(uf.find(n - 1), 0);
  EXPECT_EQ(uf.find(n / 2), 0);
}

TEST(Polyline, LengthsOpenClosedAndThroughIndices) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(polyline_length(square), 6);
  EXPECT_DOUBLE_EQ(polyline_length(square, true), 8);
  const std::vector<Vec3> helix{{1, 0, 0}, {0, 1, 1}, {-1, 0, 2}};
  EXPECT_DOUBLE_EQ(polyline_length(helix), 2 * std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(polyline_length(helix, true), 2 * std::sqrt(3.0) + std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(polyline_length(square, std::vector<int>{3, 1}), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(polyline_length(square, std::vector<int>{0, 1, 2}, true), 4 + std::sqrt(8.0));
  EXPECT_EQ(polyline_length(std::vector<Vec2>{{5, 5}}, true), 0);
  EXPECT_EQ(polyline_length(std::vector<Vec3>{}), 0);
}

TEST(Polyline, PointAtLengthWalksTheSegmentsAndClampsAtTheEnds) {
  const std::vector<Vec2> l{{0, 0}, {2, 0}, {2, 3}};
  auto [p, d] = point_at_length(l, 3);
  EXPECT_NEAR(p[0], 2, 1e-15);
  EXPECT_NEAR(p[1], 1, 1e-15);
  EXPECT_NEAR(d[0], 0, 1e-15);
  EXPECT_NEAR(d[1], 1, 1e-15);
  EXPECT_NEAR(point_at_length(l, -1).first[0], 0, 1e-15);
  EXPECT_NEAR(point_at_length(l, 9).first[1], 3, 1e-15);
  EXPECT_NEAR(point_at_length(l, 1).second[0], 1, 1e-15);
  EXPECT_EQ(point_at_length({}, 1).first, (Vec2{0, 0}));
}

TEST(Vec2, CrossAndDistance) {
  EXPECT_EQ(cross(Vec2{1, 0}, Vec2{0, 1}), 1);
  EXPECT_EQ(cross(Vec2{0, 1}, Vec2{1, 0}), -1);
  EXPECT_EQ(cross(Vec2{2, 4}, Vec2{1, 2}), 0);
  EXPECT_DOUBLE_EQ(distance(Vec2{1, 1}, Vec2{4, 5}), 5);
  EXPECT_EQ(distance(Vec2{1, 1}, Vec2{4, 5}), distance(Vec2{4, 5}, Vec2{1, 1}));
}

TEST(NumberText, WritesWhatPrintfWritesForEveryPrecision) {
  // Values of every kind: integers, halves that round either way, tiny and huge magnitudes,
  // subnormals, signed zeros, infinities, NaN, and random doubles over the whole exponent range.
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.5,
                                2.5,
                                -2.5,
                                0.125,
                                1e-7,
                                1e-5,
                                123456789.0,
                                1e17,
                                1e21,
                                1e308,
                                -1e308,
                                5e-324,
                                2.2250738585072014e-308,
                                0.1,
                                1.0 / 3,
                                9.9999999999999995e-5,
                                999999.5,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i)
    values.push_back(std::ldexp(mantissa(random), exponent(random) / 10 * 10));
  for (int i = 0; i < 2000; ++i) values.push_back(mantissa(random) * 1000);
  char buf[400];
  for (double x : values) {
    for (int p = 1; p <= 17; ++p) {
      std::snprintf(buf, sizeof buf, "%.*g", p, x);
      std::string s;
      append_general(s, x, p);
      ASSERT_EQ(s, buf) << "%." << p << "g";
    }
    for (int p = 0; p <= 10; ++p) {
      if (std::abs(x) > 1e30) continue;  // hundreds of integer digits: left out
      std::snprintf(buf, sizeof buf, "%.*f", p, x);
      std::string s = "x";
      append_fixed(s, x, p);
      ASSERT_EQ(s, std::string("x") + buf) << "%." << p << "f";
    }
  }
  for (std::size_t n :
       {std::size_t{0}, std::size_t{7}, std::size_t{1234567890123}, ~std::size_t{0}}) {
    std::snprintf(buf, sizeof buf, "%zu", n);
    std::string s;
    append_decimal(s, n);
    EXPECT_EQ(s, buf);
  }
}

TEST(HugePages, TunablesAskForThemOnlyWhereTheKernelWaitsToBeAskedAndNobodyChoseAlready) {
  const std::string madvise = "always [madvise] never\n";
  EXPECT_EQ(tunables_for_huge_pages(nullptr, madvise), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(tunables_for_huge_pages("", madvise), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(tunables_for_huge_pages("glibc.malloc.arena_max=2", madvise),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
  // Chosen already (by the user, whatever the value, or by the run before): left alone.
  EXPECT_EQ(tunables_for_huge_pages("glibc.malloc.hugetlb=0", madvise), "");
  EXPECT_EQ(tunables_for_huge_pages("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1", madvise),
            "");
  // Huge pages anyway, none at all, or no such file: nothing to ask.
  EXPECT_EQ(tunables_for_huge_pages(nullptr, "[always] madvise never\n"), "");
  EXPECT_EQ(tunables_for_huge_pages(nullptr, "always madvise [never]\n"), "");
  EXPECT_EQ(tunables_for_huge_pages(nullptr, ""), "");
}

}  // namespace
}  // namespace qc
