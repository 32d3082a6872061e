#include "v3c/syntax/video/hevc_tools.hpp"

namespace v3c {

std::vector<std::string> hevc_tools_enabled(std::span<const std::span<const uint8_t>>,
                                            Status& status) {
  status = {};
  return {};
}

}  // namespace v3c
