#include "usvtrack/studies/execution/run_list.hpp"

#include <optional>

namespace usv {

StudyRuns StudyRuns::listed(std::vector<StudyRunSpec> runs) {
  StudyRuns out;
  out.size_ = runs.size();
  out.listed_ = std::move(runs);
  return out;
}

StudyRuns StudyRuns::grid(std::vector<GridAxis> axes) {
  StudyRuns out;
  out.is_grid_ = true;
  out.size_ = grid_size(axes);
  out.axes_ = std::move(axes);
  out.label_width_ = std::to_string(out.size_ == 0 ? 0 : out.size_ - 1).size();
  return out;
}

StudyRunSpec StudyRuns::at(std::size_t i) const {
  if (!is_grid_) return listed_[i];
  StudyRunSpec spec;
  const std::string index = std::to_string(i);
  spec.label = std::string(label_width_ > index.size() ? label_width_ - index.size() : 0, '0') + index;
  spec.parameters = grid_point(axes_, i);
  std::size_t rest = i;
  std::vector<std::optional<long>> integers(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {  // as grid_point: the last axis varies fastest
    integers[k] = axes_[k].integer(rest % axes_[k].size());
    rest /= axes_[k].size();
  }
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const auto& [key, value] = spec.parameters[k];
    if (integers[k]) spec.integers.emplace_back(key, *integers[k]);
    else spec.overrides.push_back(key + "=" + value);
  }
  spec.subdir = "runs/" + spec.label;
  return spec;
}

}  // namespace usv
