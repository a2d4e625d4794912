#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/batch/batch_runs_csv.h"

namespace uavsim::sim {

// The numbers of a batch summary.json by their dotted names, as objectives and constraints
// name them: `success_rate`, `successes`, `runs`, `success_rate_ci95.0` (the lower bound),
// `failures.<reason>`, and `metrics.<column>.<count|mean|std|min|p50|p95|max>`
// (`metrics.tracking.mean_m.p95`). None where the summary holds null.
using SummaryValues = std::map<std::string, std::optional<double>>;

SummaryValues summaryValues(const nlohmann::ordered_json& summary);

// Every name a batch of `layout`'s columns has in its summary, null or not.
std::vector<std::string> summaryKeys(const RunsCsvLayout& layout);

// An arithmetic expression over the names of a batch summary (muparser: + - * / ^, ( ),
// abs, sqrt, exp, ln (and log), log10, min, max, sum, avg, if-then-else `?:` and the comparisons,
// which give 1 or 0). Names may hold dots. Checked when made: its syntax, and that every name
// is one of `keys`.
class SummaryExpression {
 public:
  // Throws LoadError located at `flag` ("--objective EXPR") with the column of the problem
  // in the expression (1-based, counted from the start of `text` + `offset`).
  SummaryExpression(const std::string& text, const std::string& flag,
                    const std::vector<std::string>& keys, std::size_t offset = 0);
  ~SummaryExpression();
  SummaryExpression(SummaryExpression&&) noexcept;
  SummaryExpression& operator=(SummaryExpression&&) noexcept;

  const std::string& text() const;
  // The summary names it reads, in order of first use.
  const std::vector<std::string>& names() const;
  // Its value; none when a name it reads is null or the value is not finite.
  std::optional<double> evaluate(const SummaryValues& values) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A constraint `LHS <= RHS` or `LHS >= RHS` (`success_rate >= 0.99`); the optimiser holds
// violation() <= 0.
class SummaryConstraint {
 public:
  // Throws LoadError located at `flag` for anything but one top-level <= or >= between two
  // expressions.
  SummaryConstraint(const std::string& text, const std::string& flag,
                    const std::vector<std::string>& keys);

  const std::string& text() const { return text_; }
  std::vector<std::string> names() const;
  // LHS - RHS for <=, RHS - LHS for >=; none when either side is none.
  std::optional<double> violation(const SummaryValues& values) const;

 private:
  struct Sides {
    std::string lhs, rhs;
    std::size_t rhs_offset = 0;
    bool at_most = true;
  };
  static Sides split(const std::string& text, const std::string& flag);
  SummaryConstraint(const std::string& text, const std::string& flag,
                    const std::vector<std::string>& keys, const Sides& sides);

  std::string text_;
  SummaryExpression lhs_, rhs_;
  bool at_most_;
};

}  // namespace uavsim::sim
