// Kort's matcher on drawings with exact answers: the relations of the chain graph, each rule
// forbidding its named assignment, the assignment solvers against brute force, a rigid motion
// recovered with every chain matched, and the Coons transformation's identities.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include <celkit/core/error.h>
#include <celkit/kort/kort_tween.h>

#include "kort/drawings.h"

namespace celkit::kort {
namespace {

using namespace drawings;

// The chain of `g` that holds stroke `stroke`.
std::size_t chain_of(const ChainGraph& g, int stroke) {
  for (std::size_t c = 0; c < g.size(); ++c)
    for (int s : g.chains()[c].strokes)
      if (s == stroke) return c;
  ADD_FAILURE() << "no chain holds stroke " << stroke;
  return 0;
}

// An H: two upright bars (each two strokes, split where the crossbar meets them) and the crossbar.
std::vector<Polyline> h_shape(cv::Point2d at) {
  return {line(at, at + cv::Point2d(0, 50)), line(at + cv::Point2d(0, 50), at + cv::Point2d(0, 100)),
          line(at + cv::Point2d(80, 0), at + cv::Point2d(80, 50)), line(at + cv::Point2d(80, 50), at + cv::Point2d(80, 100)),
          line(at + cv::Point2d(0, 50), at + cv::Point2d(80, 50))};
}

TEST(StrokeChains, StrokesThroughAJunctionAreOneChainAndALoopIsClosed) {
  std::vector<Polyline> lines = h_shape({100, 100});
  lines.push_back(circle({300, 300}, 30));
  const ChainGraph g = chain_graph(graph_of(lines));
  ASSERT_EQ(g.size(), 4u);  // two bars, the crossbar, the circle
  EXPECT_EQ(chain_of(g, 0), chain_of(g, 1));
  EXPECT_EQ(chain_of(g, 2), chain_of(g, 3));
  EXPECT_NEAR(g.chains()[chain_of(g, 0)].length(), 100, 1e-9);
  EXPECT_TRUE(g.closed(chain_of(g, 5)));
  EXPECT_FALSE(g.closed(chain_of(g, 4)));
}

TEST(StrokeChains, AnOutlineInterruptedByAnotherIsJoinedBehindIt) {
  // A horizontal line broken by an upright band it ends on from both sides: one chain, with an
  // invisible segment across the band.
  const std::vector<Polyline> lines{{{90, 150}, {110, 150}, {110, 250}, {90, 250}, {90, 150}}, line({40, 200}, {90, 200}),
                                    line({110, 200}, {160, 200})};
  const ChainGraph g = chain_graph(graph_of(lines));
  ASSERT_EQ(g.size(), 2u);
  const Chain& joined = g.chains()[chain_of(g, 1)];
  EXPECT_EQ(chain_of(g, 1), chain_of(g, 2));
  EXPECT_NEAR(joined.length(), 120, 1e-9);
  EXPECT_EQ(joined.stroke_at(0.5), -1);  // across the band: hidden
  EXPECT_GE(joined.stroke_at(0.1), 0);
}

TEST(ChainGraph, RelationsOfAnHInsideACircle) {
  std::vector<Polyline> lines = h_shape({160, 150});
  lines.push_back(circle({200, 200}, 120));
  lines.push_back(line({20, 380}, {120, 380}));  // a free line outside
  const ChainGraph g = chain_graph(graph_of(lines));
  const std::size_t left = chain_of(g, 0), cross = chain_of(g, 4), ring = chain_of(g, 5), free = chain_of(g, 6);
  EXPECT_TRUE(g.ends_at(cross, left));
  EXPECT_FALSE(g.ends_at(left, cross));
  EXPECT_TRUE(g.above(left, cross));  // the crossbar stops at the bar: the bar is above it
  EXPECT_FALSE(g.above(cross, left));
  EXPECT_TRUE(g.included(cross, ring));
  EXPECT_EQ(g.container(cross), static_cast<int>(ring));
  EXPECT_TRUE(g.contour(ring));
  EXPECT_FALSE(g.contour(cross));
  EXPECT_TRUE(g.isolated(free));
  EXPECT_TRUE(g.isolated(left));  // its ends touch nothing; the crossbar touches its middle
  EXPECT_FALSE(g.isolated_start(cross) || g.isolated_end(cross));
}

TEST(Rules, AnOpenChainNeverMatchesAClosedOne) {
  const StrokeGraph a = graph_of({line({50, 50}, {150, 80}), circle({300, 300}, 40)});
  const ChainGraph ga = chain_graph(a);
  const RuleSet rules(ga, ga);
  const std::size_t open = chain_of(ga, 0), closed = chain_of(ga, 1);
  EXPECT_FALSE(rules.allowed(open, closed));
  EXPECT_EQ(rules.forbidding(open, closed), "open-contour-to-closed");
  EXPECT_FALSE(rules.allowed(closed, open));
  EXPECT_TRUE(rules.allowed(open, open));
  EXPECT_TRUE(rules.allowed(closed, closed));
  const RuleSet off(ga, ga, {"open-contour-to-closed", "closed-contour-to-open"});
  EXPECT_TRUE(off.allowed(open, closed));

  // Key B's circle is open (an arc at the same place): key A's closed circle stays unassigned
  // rather than being matched to it.
  const StrokeGraph b = graph_of({line({50, 50}, {150, 80}), arc({300, 300}, 40, 0.3, 2 * CV_PI)});
  const KortMatching m(a, b);
  EXPECT_FALSE(m.match_of_a(closed).has_value());
  ASSERT_TRUE(m.match_of_a(open).has_value());
  EXPECT_EQ(m.matches()[*m.match_of_a(open)].b, chain_of(m.graph_b(), 0));
}

TEST(Rules, AnIncludedChainStaysInsideItsContainer) {
  const StrokeGraph g = graph_of({circle({200, 200}, 100), circle({230, 200}, 20)});
  const ChainGraph ga = chain_graph(g);
  const std::size_t big = chain_of(ga, 0), small = chain_of(ga, 1);
  ASSERT_TRUE(ga.included(small, big));
  const RuleSet rules(ga, ga);
  EXPECT_FALSE(rules.compatible(small, big, big, small));
  EXPECT_EQ(rules.forbidding(small, big, big, small), "inclusion");
  EXPECT_TRUE(rules.compatible(small, small, big, big));
  const RuleSet off(ga, ga, {"inclusion"});
  EXPECT_TRUE(off.compatible(small, big, big, small));
}

TEST(Rules, TheLayeringOrderIsNotInverted) {
  const ChainGraph g = chain_graph(graph_of(h_shape({100, 100})));
  const std::size_t left = chain_of(g, 0), cross = chain_of(g, 4);
  const RuleSet rules(g, g);
  EXPECT_EQ(rules.forbidding(left, cross, cross, left), "layering");
  EXPECT_TRUE(rules.compatible(left, left, cross, cross));
}

TEST(Rules, AnIsolatedChainDoesNotMatchOneAdjacentAtBothEnds) {
  const ChainGraph ga = chain_graph(graph_of({line({50, 300}, {150, 300})}));
  const ChainGraph gb = chain_graph(graph_of(h_shape({100, 100})));
  const RuleSet rules(ga, gb);
  EXPECT_EQ(rules.forbidding(0, chain_of(gb, 4)), "isolated-to-adjacent");
}

TEST(Rules, UserGroupsMoveTogether) {
  const StrokeGraph g = graph_of({line({50, 50}, {100, 50}), line({50, 150}, {100, 150}), line({300, 300}, {350, 300})});
  const ChainGraph ga(group_stroke_chains(g), {400, 400}, {{0, 1}});
  const ChainGraph gb(group_stroke_chains(g), {400, 400}, {{0, 1}});
  const RuleSet rules(ga, gb);
  EXPECT_TRUE(rules.compatible(0, 0, 1, 1));
  EXPECT_EQ(rules.forbidding(0, 0, 1, 2), "group");
}

TEST(Rules, AnUnknownRuleIsNamed) {
  const ChainGraph g = chain_graph(graph_of({line({50, 50}, {100, 50})}));
  try {
    RuleSet(g, g, {"no-such-rule"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-rule"), std::string::npos) << e.what();
  }
}

// The lowest total by trying every partial one-to-one assignment.
double brute_force(const AssignmentProblem& p, std::size_t a, Assignment& match, std::vector<char>& taken) {
  if (a == p.m) {
    for (std::size_t i = 0; i < p.m; ++i)
      for (std::size_t j = i + 1; j < p.m; ++j)
        if (match[i] >= 0 && match[j] >= 0 && p.compatible &&
            !p.compatible(i, static_cast<std::size_t>(match[i]), j, static_cast<std::size_t>(match[j]))) return kForbidden;
    return assignment_cost(p, match);
  }
  match[a] = -1;
  double best = brute_force(p, a + 1, match, taken);
  for (std::size_t x = 0; x < p.n; ++x) {
    if (taken[x] || !std::isfinite(p.at(a, x))) continue;
    taken[x] = 1, match[a] = static_cast<int>(x);
    best = std::min(best, brute_force(p, a + 1, match, taken));
    taken[x] = 0, match[a] = -1;
  }
  return best;
}

AssignmentProblem random_problem(std::mt19937& random, std::size_t m, std::size_t n) {
  std::uniform_real_distribution<double> cost(0, 3);
  AssignmentProblem p;
  p.m = m, p.n = n, p.unassigned = 1;
  for (std::size_t k = 0; k < m * n; ++k) p.cost.push_back(cost(random) < 0.4 ? kForbidden : cost(random));
  return p;
}

TEST(Assignment, HungarianAndMetropolisReachTheExactMinimum) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const AssignmentProblem p = random_problem(random, 3 + trial % 3, 4 - trial % 2);
    Assignment scratch(p.m, -1);
    std::vector<char> taken(p.n, 0);
    const double exact = brute_force(p, 0, scratch, taken);
    EXPECT_NEAR(assignment_cost(p, hungarian_assignment(p)), exact, 1e-9) << "trial " << trial;
    EXPECT_NEAR(assignment_cost(p, metropolis_assignment(p, {static_cast<std::uint64_t>(trial)})), exact, 1e-9) << "trial " << trial;
  }
}

TEST(Assignment, MetropolisKeepsTheTwoAssignmentRules) {
  // 0 -> 0 and 1 -> 1 are the cheapest, but a rule forbids them together.
  AssignmentProblem p;
  p.m = p.n = 2, p.unassigned = 5, p.cost = {0.1, 1.0, 1.0, 0.1};
  p.compatible = [](std::size_t a, std::size_t x, std::size_t b, std::size_t y) { return !(a != b && x == a && y == b); };
  const Assignment h = hungarian_assignment(p), m = metropolis_assignment(p);
  EXPECT_NEAR(assignment_cost(p, h), 0.2, 1e-12);  // the Hungarian algorithm ignores the rule
  EXPECT_EQ(incompatible_pairs(p, h), 1);
  EXPECT_EQ(incompatible_pairs(p, m), 0);
  Assignment scratch(2, -1);
  std::vector<char> taken(2, 0);
  EXPECT_NEAR(assignment_cost(p, m), brute_force(p, 0, scratch, taken), 1e-12);  // 2.0: 0 -> 1, 1 -> 0
}

// A drawing of several kinds of chain: a ring with a square inside, an H, a free curve.
std::vector<Polyline> scene() {
  std::vector<Polyline> lines = h_shape({220, 60});
  lines.push_back(circle({120, 250}, 70));
  lines.push_back({{100, 230}, {140, 230}, {140, 270}, {100, 270}, {100, 230}});
  lines.push_back(arc({300, 300}, 50, 0.2, 2.4));
  lines.push_back(line({40, 40}, {120, 90}));
  return lines;
}

TEST(KortMatching, ARigidMotionIsRecoveredWithEveryChainMatched) {
  const auto motion = [](cv::Point2d p) {
    const double a = 6 * CV_PI / 180, c = std::cos(a), s = std::sin(a);
    const cv::Point2d d = p - cv::Point2d(200, 200);
    return cv::Point2d(200 + c * d.x - s * d.y + 14, 200 + s * d.x + c * d.y - 9);
  };
  const StrokeGraph a = graph_of(scene()), b = graph_of(scene(), motion);
  const KortMatching m(a, b);
  EXPECT_EQ(m.matches().size(), m.graph_a().size());
  for (const Stroke& s : a.strokes) {
    const auto partner = m.partner_of_stroke(s.id);
    ASSERT_TRUE(partner.has_value()) << "stroke " << s.id;
    EXPECT_EQ(*partner, s.id);
  }
  EXPECT_NEAR(m.report().metropolis_cost, m.report().hungarian_cost, 1e-9);
}

TEST(KortMatching, BadGuidanceIsNamed) {
  const StrokeGraph a = graph_of(scene());
  const auto fails = [&](KortOptions o, const std::string& expect) {
    o.source = "edits.json";
    try {
      KortMatching(a, a, o);
      ADD_FAILURE() << "no error for " << expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("edits.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  KortOptions groups;
  groups.groups_a = {{0, 99}};
  fails(groups, "no chain 99");
  KortOptions rule;
  rule.rules_off = {"gravity"};
  fails(rule, "gravity");
  KortOptions path;
  path.paths = {{{10, 10}}};
  fails(path, "at least 2 points");
  KortOptions removed;
  removed.remove_paths = {{399, 5}};
  fails(removed, "no animation path");
}

TEST(KortMatching, ADrawnPathForcesItsAssignment) {
  // The free line of key A is sent to key B's arc by a drawn path; without it, each matches its own.
  const StrokeGraph a = graph_of(scene());
  KortOptions o;
  o.rules_off = {"isolated-to-adjacent"};
  o.paths = {{{40, 40}, {200, 150}, {300 + 50 * std::cos(0.2), 300 + 50 * std::sin(0.2)}}};
  const KortMatching m(a, a, o);
  const std::size_t free_line = chain_of(m.graph_a(), 8), arc_chain = chain_of(m.graph_b(), 7);
  ASSERT_TRUE(m.match_of_a(free_line).has_value());
  const ChainMatch& match = m.matches()[*m.match_of_a(free_line)];
  EXPECT_EQ(match.b, arc_chain);
  EXPECT_TRUE(match.user);
}

TEST(Coons, StraightPathsGiveTheLinearInterpolationAndBentOnesPassThroughTheirPaths) {
  const Chain a = make_chain(0, arc({100, 100}, 60, 0, 2)), b = make_chain(1, line({200, 80}, {300, 190}));
  const ChainPair pair(a, b, Frame{}, Frame{}, 50);
  Configuration x;
  x.paths = {{0, 0, {}, false}, {0.4, 0.3, {}, false}, {1, 1, {}, false}};
  for (auto& p : x.paths) p.control = 0.5 * (pair.point_a(x, p.alpha) + pair.point_b(x, p.beta));
  for (double s : {0.0, 0.13, 0.4, 0.77, 1.0}) {
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
      const cv::Point2d linear = (1 - t) * pair.point_a(x, s) + t * pair.point_b(x, pair.map(x, s));
      EXPECT_LT(cv::norm(pair.inbetween(x, s, t) - linear), 1e-9) << s << " " << t;
    }
  }
  x.paths[1].control += cv::Point2d(30, -40);
  for (double t : {0.0, 0.3, 0.5, 0.9, 1.0}) EXPECT_LT(cv::norm(pair.inbetween(x, 0.4, t) - pair.path(x, 1, t)), 1e-9);
  EXPECT_LT(cv::norm(pair.inbetween(x, 0.2, 0) - pair.point_a(x, 0.2)), 1e-9);
  EXPECT_LT(cv::norm(pair.inbetween(x, 0.2, 1) - pair.point_b(x, pair.map(x, 0.2))), 1e-9);
}

// How far the vertex of `drawn` farthest from `expected`'s strokes lies from them, px.
double farthest_vertex(const StrokeGraph& drawn, const StrokeGraph& expected) {
  double worst = 0;
  for (const Stroke& s : drawn.strokes) {
    for (const StrokeVertex& v : s.points) {
      double best = 1e9;
      for (const Stroke& k : expected.strokes) {
        double d = 0;
        nearest_position(stroke_polyline(k), v.position, &d);
        best = std::min(best, d);
      }
      worst = std::max(worst, best);
    }
  }
  return worst;
}

TEST(Coons, TheTransformOfIdenticalKeysIsTheKey) {
  const StrokeGraph g = graph_of(scene());
  const KortTween tween(g, g);
  ASSERT_EQ(tween.matching().matches().size(), tween.matching().graph_a().size());
  for (double t : {0.0, 0.3, 0.5, 1.0}) {
    EXPECT_LT(farthest_vertex(tween.at(t), g), 1e-6) << "t " << t;
  }
}

TEST(KortTween, TheTracedInbetweenNamesEachStrokesPointsInBothKeys) {
  // The scene shifted by (14, -9): every point comes from key A's drawing, and its partner in
  // key B is the same point shifted.
  const cv::Point2d shift(14, -9);
  const StrokeGraph a = graph_of(scene()), b = graph_of(scene(), [&](cv::Point2d p) { return p + shift; });
  const KortTween tween(a, b);
  const TracedInbetween in = tween.traced(0.4);
  EXPECT_LT(farthest_vertex(in.graph, tween.at(0.4)), 1e-12);
  ASSERT_EQ(in.origins.size(), in.graph.strokes.size());
  for (std::size_t s = 0; s < in.origins.size(); ++s) {
    const StrokeOrigin& o = in.origins[s];
    ASSERT_EQ(o.in_a.size(), in.graph.strokes[s].points.size());
    ASSERT_EQ(o.in_b.size(), o.in_a.size());
    StrokeGraph from_a;
    from_a.strokes = {{0, 0, 1, o.in_a}};
    EXPECT_LT(farthest_vertex(from_a, a), 1e-6);
    for (std::size_t i = 0; i < o.in_a.size(); ++i) EXPECT_LT(cv::norm(o.in_b[i].position - o.in_a[i].position - shift), 1e-6);
  }
}

TEST(KortTween, ASkeletonThatMovesWithTheDrawingCarriesItExactly) {
  // The scene shifted by (14, -9), and a bone that makes the same motion: every point keeps its
  // skeletal coordinates, so at t the drawing is key A shifted by t (14, -9). (Under a rotation
  // the drawing's frames, which carry shift and stretch but not turn, leave Kort's mapping
  // sliding along the chains, and the inbetween is no longer exact: see chain_graph.h.)
  const cv::Point2d shift(14, -9);
  const auto motion = [&](cv::Point2d p) { return p + shift; };
  const StrokeGraph a = graph_of(scene()), b = graph_of(scene(), motion);
  tween::Skeleton sa;
  sa.joints = {{"pivot", {200, 200}}, {"tip", {300, 200}}}, sa.bones = {{"bone", 0, 1}};
  tween::Skeleton sb = sa;
  for (auto& j : sb.joints) j.position = motion(j.position);
  KortTweenOptions o;
  o.skeletal = tween::SkeletalOptions{sa, sb, {}};
  const KortTween tween(a, b, o);
  ASSERT_NE(tween.skeletal(), nullptr);
  ASSERT_EQ(tween.matching().matches().size(), tween.matching().graph_a().size());
  EXPECT_EQ(tween.skeletal_run_strokes().size(), a.strokes.size());  // a run per stroke of A
  for (double t : {0.25, 0.5, 0.75}) {
    const StrokeGraph want = graph_of(scene(), [&](cv::Point2d p) { return p + t * shift; });
    EXPECT_LT(farthest_vertex(tween.at(t), want), 1e-6) << "t " << t;
  }
}

}  // namespace
}  // namespace celkit::kort
