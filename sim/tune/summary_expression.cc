#include "sim/tune/summary_expression.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "sim/batch/batch_summary.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

constexpr const char* kNameChars =
    "0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.";
constexpr const char* kStatistics = "count, mean, std, min, p50, p95, max";

void flatten(const nlohmann::ordered_json& j, const std::string& name, SummaryValues& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      flatten(value, name.empty() ? key : name + "." + key, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], name + "." + std::to_string(i), out);
  } else if (j.is_number()) {
    out[name] = j.get<double>();
  } else if (j.is_null()) {
    out[name] = std::nullopt;
  }
}

bool isNameChar(char c) { return std::string_view(kNameChars).find(c) != std::string_view::npos; }

// Where `name` first stands as a whole name in `text` (0-based), or 0.
std::size_t positionOf(const std::string& text, const std::string& name) {
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !isNameChar(text[at - 1]);
    const std::size_t end = at + name.size();
    if (starts && (end == text.size() || !isNameChar(text[end]))) return at;
  }
  return 0;
}

// What is wrong with a name that is no summary key, and what would be one.
std::string unknownName(const std::string& name, const std::vector<std::string>& keys) {
  const std::string what = "'" + name + "' is no key of a batch summary.json; ";
  if (name.rfind("metrics.", 0) == 0) {
    std::set<std::string> columns;
    for (const std::string& key : keys) {
      if (key.rfind("metrics.", 0) == 0) columns.insert(key.substr(8, key.rfind('.') - 8));
    }
    const std::size_t last = name.rfind('.');
    const std::string column = last > 8 ? name.substr(8, last - 8) : "";
    if (columns.count(column)) {
      return what + "expected a statistic of metrics." + column + ": " + kStatistics;
    }
    if (columns.count(name.substr(8))) {
      return what + "expected metrics." + name.substr(8) + ".STAT with STAT one of " + kStatistics;
    }
    std::string list;
    for (const std::string& c : columns) list += (list.empty() ? "" : ", ") + c;
    return what + "expected metrics.COLUMN.STAT with COLUMN a runs.csv metric (" + list +
           ") and STAT one of " + kStatistics;
  }
  return what +
         "expected success_rate, successes, runs, success_rate_ci95.0 (its lower "
         "bound) or .1, failures.REASON, or metrics.COLUMN.STAT (metrics.tracking.mean_m.p95)";
}

// The values muparser reads, by address (a node map keeps them in place), and their names
// in order of first use.
struct VariableStore {
  std::map<std::string, double> values;
  std::vector<std::string> names;
};

double* newVariable(const char* name, void* store) {
  auto* variables = static_cast<VariableStore*>(store);
  auto [it, added] = variables->values.emplace(name, 0.0);
  if (added) variables->names.push_back(name);
  return &it->second;
}

}  // namespace

SummaryValues summaryValues(const nlohmann::ordered_json& summary) {
  SummaryValues values;
  flatten(summary, "", values);
  return values;
}

std::vector<std::string> summaryKeys(const RunsCsvLayout& layout) {
  // The summary of one successful run with every metric: every name a summary can have.
  RunsCsvRow row;
  row.success = true;
  row.metrics.assign(layout.metrics.size(), 0.0);
  row.samples.assign(layout.samples.size(), "");
  std::vector<std::string> keys;
  for (const auto& [name, value] : summaryValues(batchSummaryJson({}, layout, {row}))) {
    keys.push_back(name);
  }
  return keys;
}

struct SummaryExpression::Impl {
  std::string text;
  VariableStore variables;
  mu::Parser parser;
};

SummaryExpression::SummaryExpression(const std::string& text, const std::string& flag,
                                     const std::vector<std::string>& keys, std::size_t offset)
    : impl_(std::make_unique<Impl>()) {
  impl_->text = text;
  const auto fail = [&](std::size_t position, const std::string& why) {
    throw LoadError(flag, 0, 0, "column " + std::to_string(offset + position + 1) + ": " + why);
  };
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(c); })) {
    fail(0, "expected an expression over the batch summary's keys, got nothing");
  }
  try {
    impl_->parser.DefineNameChars(kNameChars);
    impl_->parser.SetVarFactory(newVariable, &impl_->variables);
    impl_->parser.SetExpr(text);
    impl_->parser.GetUsedVar();  // parses, and makes the variables it names
  } catch (const mu::Parser::exception_type& e) {
    // Its message names a position of its own (in the text with a space it appends): the
    // column says it here, at most just past the end.
    const std::string message =
        std::regex_replace(e.GetMsg(), std::regex(" at position [0-9]+"), "");
    fail(std::min(static_cast<std::size_t>(std::max(0, e.GetPos())), text.size()), message);
  }
  const std::set<std::string> known(keys.begin(), keys.end());
  for (const std::string& name : impl_->variables.names) {
    if (!known.count(name)) fail(positionOf(text, name), unknownName(name, keys));
  }
}

SummaryExpression::~SummaryExpression() = default;
SummaryExpression::SummaryExpression(SummaryExpression&&) noexcept = default;
SummaryExpression& SummaryExpression::operator=(SummaryExpression&&) noexcept = default;

const std::string& SummaryExpression::text() const { return impl_->text; }

const std::vector<std::string>& SummaryExpression::names() const { return impl_->variables.names; }

std::optional<double> SummaryExpression::evaluate(const SummaryValues& values) const {
  for (const std::string& name : impl_->variables.names) {
    const auto it = values.find(name);
    if (it == values.end() || !it->second) return std::nullopt;
    impl_->variables.values[name] = *it->second;
  }
  double result = 0.0;
  try {
    result = impl_->parser.Eval();
  } catch (const mu::Parser::exception_type&) {
    return std::nullopt;
  }
  if (!std::isfinite(result)) return std::nullopt;
  return result;
}

SummaryConstraint::Sides SummaryConstraint::split(const std::string& text,
                                                  const std::string& flag) {
  const auto fail = [&](std::size_t position, const std::string& why) {
    throw LoadError(flag, 0, 0, "column " + std::to_string(position + 1) + ": " + why);
  };
  const std::string expected =
      "expected one comparison LHS <= RHS or LHS >= RHS (success_rate >= 0.99)";
  std::optional<std::size_t> at;
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth != 0 || (c != '<' && c != '>' && c != '=' && c != '!')) continue;
    const bool two = i + 1 < text.size() && text[i + 1] == '=';
    if ((c == '<' || c == '>') && two) {
      if (at) fail(i, expected + ", got a second comparison");
      at = i;
      ++i;
    } else if (c == '<' || c == '>') {
      fail(i, std::string("a strict '") + c + "' is no constraint an optimiser can hold; use '" +
                  c + "='");
    } else if (two) {
      fail(i, expected + ", got '" + c + "='");
    }
  }
  if (!at) fail(0, expected);
  return {text.substr(0, *at), text.substr(*at + 2), *at + 2, text[*at] == '<'};
}

SummaryConstraint::SummaryConstraint(const std::string& text, const std::string& flag,
                                     const std::vector<std::string>& keys)
    : SummaryConstraint(text, flag, keys, split(text, flag)) {}

SummaryConstraint::SummaryConstraint(const std::string& text, const std::string& flag,
                                     const std::vector<std::string>& keys, const Sides& sides)
    : text_(text),
      lhs_(sides.lhs, flag, keys, 0),
      rhs_(sides.rhs, flag, keys, sides.rhs_offset),
      at_most_(sides.at_most) {}

std::vector<std::string> SummaryConstraint::names() const {
  std::vector<std::string> all = lhs_.names();
  for (const std::string& n : rhs_.names()) {
    if (std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
  }
  return all;
}

std::optional<double> SummaryConstraint::violation(const SummaryValues& values) const {
  const std::optional<double> l = lhs_.evaluate(values), r = rhs_.evaluate(values);
  if (!l || !r) return std::nullopt;
  return at_most_ ? *l - *r : *r - *l;
}

}  // namespace uavsim::sim
