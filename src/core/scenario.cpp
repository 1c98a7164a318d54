#include "hstdyn/core/scenario.hpp"

namespace hstdyn {

InputError located(const Scenario& sc, const InputError& e) {
  if (!e.file().empty() || e.line() > 0) return e;
  const auto it = sc.origins.find(e.key());
  if (it == sc.origins.end()) return InputError(sc.source, 0, e.key(), e.detail());
  return InputError(it->second.file, it->second.line, e.key(), e.detail());
}

}  // namespace hstdyn
