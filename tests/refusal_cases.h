#pragma once

// Tables of option values a library refuses by name (InvalidValue, core/require.h), for the
// suites of control/, planning/ and sim/: each row validates options changed one way.

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <span>
#include <string>

#include "core/require.h"

namespace uavsim::testing {

struct RefusalCase {
  std::function<void()> check;
  const char* refused;  // the field the InvalidValue names; "": accepted
};

// A check of `options` changed by `change`, then validated.
template <class Options, class Change>
std::function<void()> validating(Options options, Change change) {
  return [options, change]() mutable {
    change(options);
    options.validate();
  };
}

// The field an InvalidValue of `check` names ("" when it passes).
inline std::string refusedName(const std::function<void()>& check) {
  try {
    check();
  } catch (const InvalidValue& e) {
    return e.name();
  }
  return "";
}

inline void expectRefusals(std::span<const RefusalCase> cases) {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(refusedName(cases[i].check), cases[i].refused) << "case " << i;
  }
}

}  // namespace uavsim::testing
