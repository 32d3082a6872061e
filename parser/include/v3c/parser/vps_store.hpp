// The V3C parameter sets received so far, by vps_v3c_parameter_set_id (0..15). A later VPS with
// the same id replaces the earlier one.
#pragma once

#include <array>
#include <optional>

#include "v3c/syntax/v3c/v3c_parameter_set.hpp"

namespace v3c {

class VpsStore {
 public:
  static constexpr unsigned kIds = 16;  // vps_v3c_parameter_set_id is u(4)

  void put(const V3cParameterSet& vps) { sets_[vps.vps_v3c_parameter_set_id % kIds] = vps; }
  const V3cParameterSet* get(unsigned id) const {
    return id < sets_.size() && sets_[id] ? &*sets_[id] : nullptr;
  }

 private:
  std::array<std::optional<V3cParameterSet>, kIds> sets_;
};

}  // namespace v3c
