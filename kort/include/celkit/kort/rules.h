#pragma once
// The rules of Kort Sec. 5.3, one table: each forbids a set of assignments between the chains
// of two stroke chain graphs G1 (key A) and G2 (key B), either one assignment a -> x or two
// together, a -> y with b -> x. The paper writes them from G1 to G2; celkit applies each both
// ways (key B's chains against key A's too), so that which key comes first does not change the
// matching. Any rule can be switched off by name (the edits' "rules_off").
#include <string>
#include <string_view>
#include <vector>

#include <celkit/kort/chain_graph.h>

namespace celkit::kort {

struct Rule {
  std::string_view name;
  std::string_view statement;  // as the paper states it
  // Exactly one is set: a -> x forbidden; or a -> y together with b -> x forbidden.
  bool (*forbids)(const ChainGraph& g1, std::size_t a, const ChainGraph& g2, std::size_t x) = nullptr;
  bool (*forbids_pair)(const ChainGraph& g1, std::size_t a, std::size_t b, const ChainGraph& g2, std::size_t x,
                       std::size_t y) = nullptr;
};

// Every rule of the paper, in its order.
const std::vector<Rule>& kort_rules();

class RuleSet {
 public:
  // Throws InputError naming an unknown rule.
  RuleSet(const ChainGraph& g1, const ChainGraph& g2, const std::vector<std::string>& off = {});

  // May a -> x be assigned at all?
  bool allowed(std::size_t a, std::size_t x) const { return allowed_[a * g2_.size() + x] != 0; }
  // May a -> x and b -> y both be assigned?
  bool compatible(std::size_t a, std::size_t x, std::size_t b, std::size_t y) const;
  // The enabled rule that forbids a -> x (empty if none does).
  std::string_view forbidding(std::size_t a, std::size_t x) const;
  std::string_view forbidding(std::size_t a, std::size_t x, std::size_t b, std::size_t y) const;
  const std::vector<const Rule*>& enabled() const { return enabled_; }

 private:
  const ChainGraph& g1_;
  const ChainGraph& g2_;
  std::vector<const Rule*> enabled_, pair_rules_;
  std::vector<char> allowed_;
};

}  // namespace celkit::kort
