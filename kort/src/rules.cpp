#include <celkit/kort/rules.h>

#include <algorithm>

#include <celkit/core/error.h>

namespace celkit::kort {
namespace {

using G = ChainGraph;

const std::vector<Rule> kRules = {
    {"layering", "above(a, b) and above(x, y) => not (a -> y, b -> x)", nullptr,
     [](const G& g1, std::size_t a, std::size_t b, const G& g2, std::size_t x, std::size_t y) {
       return g1.above(a, b) && g2.above(x, y);
     }},
    {"inclusion", "included(a, b) and included(x, y) => not (a -> y, b -> x)", nullptr,
     [](const G& g1, std::size_t a, std::size_t b, const G& g2, std::size_t x, std::size_t y) {
       return g1.included(a, b) && g2.included(x, y);
     }},
    {"open-contour-to-closed", "not closed(a) and contour(a) and closed(x) => not (a -> x)",
     [](const G& g1, std::size_t a, const G& g2, std::size_t x) { return !g1.closed(a) && g1.contour(a) && g2.closed(x); },
     nullptr},
    {"open-dangling-to-closed", "not closed(a) and dangling(a) and closed(x) => not (a -> x)",
     [](const G& g1, std::size_t a, const G& g2, std::size_t x) { return !g1.closed(a) && g1.dangling(a) && g2.closed(x); },
     nullptr},
    {"closed-contour-to-open", "closed(a) and contour(a) and not closed(x) => not (a -> x)",
     [](const G& g1, std::size_t a, const G& g2, std::size_t x) { return g1.closed(a) && g1.contour(a) && !g2.closed(x); },
     nullptr},
    {"isolated-to-adjacent",
     "isolated(a) and not closed(a) and not closed(x) and not isolatedEnd(x) and not isolatedStart(x) => not (a -> x)",
     [](const G& g1, std::size_t a, const G& g2, std::size_t x) {
       return g1.isolated(a) && !g1.closed(a) && !g2.closed(x) && !g2.isolated_end(x) && !g2.isolated_start(x);
     },
     nullptr},
    {"leaving", "leaving(a, b) and leaving(x, y) => not (a -> y, b -> x)", nullptr,
     [](const G& g1, std::size_t a, std::size_t b, const G& g2, std::size_t x, std::size_t y) {
       return g1.leaving(a, b) && g2.leaving(x, y);
     }},
    {"group", "shareGroup(a, b) and not shareGroup(x, y) => not (a -> y, b -> x); only where both keys have groups", nullptr,
     [](const G& g1, std::size_t a, std::size_t b, const G& g2, std::size_t x, std::size_t y) {
       return g1.share_group(a, b) && g2.has_groups() && !g2.share_group(x, y);
     }},
};

}  // namespace

const std::vector<Rule>& kort_rules() { return kRules; }

RuleSet::RuleSet(const ChainGraph& g1, const ChainGraph& g2, const std::vector<std::string>& off) : g1_(g1), g2_(g2) {
  for (const std::string& name : off) {
    if (std::none_of(kRules.begin(), kRules.end(), [&](const Rule& r) { return r.name == name; })) {
      std::string known;
      for (const Rule& r : kRules) known += (known.empty() ? "" : ", ") + std::string(r.name);
      throw InputError("rules_off: there is no rule \"" + name + "\" (the rules: " + known + ")");
    }
  }
  for (const Rule& r : kRules) {
    if (std::find(off.begin(), off.end(), r.name) != off.end()) continue;
    enabled_.push_back(&r);
    if (r.forbids_pair) pair_rules_.push_back(&r);
  }
  allowed_.assign(g1.size() * g2.size(), 1);
  for (std::size_t a = 0; a < g1.size(); ++a)
    for (std::size_t x = 0; x < g2.size(); ++x) allowed_[a * g2.size() + x] = forbidding(a, x).empty();
}

std::string_view RuleSet::forbidding(std::size_t a, std::size_t x) const {
  for (const Rule* r : enabled_)
    if (r->forbids && (r->forbids(g1_, a, g2_, x) || r->forbids(g2_, x, g1_, a))) return r->name;
  return {};
}

// a -> x with b -> y is the paper's (a -> y', b -> x') with y' = x, x' = y; both ways round.
std::string_view RuleSet::forbidding(std::size_t a, std::size_t x, std::size_t b, std::size_t y) const {
  for (const Rule* r : pair_rules_) {
    if (r->forbids_pair(g1_, a, b, g2_, y, x) || r->forbids_pair(g1_, b, a, g2_, x, y) ||
        r->forbids_pair(g2_, x, y, g1_, b, a) || r->forbids_pair(g2_, y, x, g1_, a, b)) return r->name;
  }
  return {};
}

bool RuleSet::compatible(std::size_t a, std::size_t x, std::size_t b, std::size_t y) const {
  return forbidding(a, x, b, y).empty();
}

}  // namespace celkit::kort
