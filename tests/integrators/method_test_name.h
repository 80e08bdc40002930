// GoogleTest name of a test parameterised over method names: "generalized-alpha" becomes
// "generalized_alpha" (test names may not hold '-').
#pragma once

#include <string>

namespace railsim::integrators::testing {

struct MethodTestName {
  template <class Info>
  std::string operator()(const Info& info) const {
    std::string name = info.param;
    for (auto& c : name) {
      if (c == '-') c = '_';
    }
    return name;
  }
};

}  // namespace railsim::integrators::testing
