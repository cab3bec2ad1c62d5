// Roundoff.cpp: the price fixpoint (see Roundoff.h).
#include "roundoff/Roundoff.h"
#include "roundoff/Transfer.h"

#include <string>
#include <utility>

namespace fx::roundoff {

Priced settle(const ir::Module &m, ranges::Result &r, const Config &cfg, DiagList &diags) {
  Priced out;
  DiagList scratch, found, fixed_domain;
  out.plan = scale::choose(m, r, scratch, cfg.word_bits, cfg.locks);
  for (int round = 1;; ++round) {
    out.pricing = scale::to_pricing(out.plan, cfg.rounding);
    fixed_domain = DiagList();
    ranges::with_errors(m, cfg.range, Transfer(out.pricing), r, fixed_domain);
    found = DiagList();
    scale::Plan next = scale::choose(m, r, found, cfg.word_bits, cfg.locks);
    if (scale::same_prices(next, out.plan))
      break;
    if (round == kMaxRounds) {
      // The error bounds are those of out.plan, whose words may not hold every fixed-point
      // value: name the first value whose price still had to change.
      std::string name = "a value";
      ir::SrcLoc loc;
      for (size_t k = 0; k < next.keys.size(); ++k)
        if (next.keys[k].price != out.plan.keys[k].price) {
          name = "'" + r.values[k].name + "'";
          loc = r.values[k].decl_loc;
          break;
        }
      found.add(FindingId::Overflow, loc,
                "after " + std::to_string(round) + " rounds of price selection the prices still change: the "
                "fixed-point values of " + name + " may not fit its word");
      break;
    }
    out.plan = std::move(next);
  }
  for (Diag &d : found.items)
    diags.items.push_back(std::move(d));
  for (Diag &d : fixed_domain.items) // those of the plan whose bounds r holds
    diags.items.push_back(std::move(d));
  return out;
}

} // namespace fx::roundoff
