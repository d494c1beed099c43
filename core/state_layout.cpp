#include "usvtrack/core/state_layout.hpp"

#include <stdexcept>

namespace usv {

Vec3 StateBlock::vec3(const double* y) const {
  if (size != 3)
    throw std::logic_error("state block '" + name + "' has " + std::to_string(size) + " entries, not 3");
  return Vec3(y[offset], y[offset + 1], y[offset + 2]);
}

StateLayout& StateLayout::add(const std::string& name, std::size_t size) {
  if (name.empty()) throw std::invalid_argument("a state block needs a name");
  if (has(name)) throw std::invalid_argument("the state layout has a block '" + name + "' already");
  blocks_.push_back({name, size_, size});
  size_ += size;
  return *this;
}

bool StateLayout::has(const std::string& name) const {
  for (const auto& b : blocks_)
    if (b.name == name) return true;
  return false;
}

const StateBlock& StateLayout::block(const std::string& name) const {
  for (const auto& b : blocks_)
    if (b.name == name) return b;
  std::string names;
  for (const auto& b : blocks_) names += (names.empty() ? "" : ", ") + b.name;
  throw std::out_of_range("the state has no block '" + name + "'; its blocks: " + (names.empty() ? "none" : names));
}

}  // namespace usv
