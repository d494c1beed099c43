#pragma once
// The named blocks of a state vector: which entries of y are what. A system reports its layout,
// so that code reading a state (the recorded outputs, a summary's final state, a claim check)
// takes a block by name instead of computing where it starts.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct StateBlock {
  std::string name;
  std::size_t offset = 0;  // its first entry in y
  std::size_t size = 0;

  // Its entries of a whole state y.
  const double* in(const double* y) const { return y + offset; }
  double* in(double* y) const { return y + offset; }
  std::vector<double> values(const double* y) const { return std::vector<double>(y + offset, y + offset + size); }
  // The block as a 3-vector; throws std::logic_error for a block of another size.
  Vec3 vec3(const double* y) const;
};

class StateLayout {
 public:
  // Appends a block after the last one; throws std::invalid_argument for an empty name or one
  // already taken.
  StateLayout& add(const std::string& name, std::size_t size);

  const std::vector<StateBlock>& blocks() const { return blocks_; }
  std::size_t size() const { return size_; }  // the entries of all blocks
  bool has(const std::string& name) const;
  // The block of that name; throws std::out_of_range naming it and the blocks there are.
  const StateBlock& block(const std::string& name) const;

 private:
  std::vector<StateBlock> blocks_;
  std::size_t size_ = 0;
};

}  // namespace usv
USVTRACK_API_END
