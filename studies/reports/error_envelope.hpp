#pragma once
// The error envelope of a Monte Carlo study (envelope.csv): at each time of the runs' errors.csv,
// over the runs that reached it, the mean, standard deviation (n - 1), least and largest value of
// each tracking error eta_e,i and the largest |eta_e,i|. Runs are added one file at a time, so the
// envelope's memory grows with the length of a run, not with the number of runs.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace usv {

class ErrorEnvelope {
 public:
  // Adds the errors.csv at path. Returns false, adding nothing, when the file cannot be read or
  // its times are not those of the runs added before (another output grid).
  bool add_file(const std::string& path);
  std::size_t runs() const { return runs_; }
  // envelope.csv: t, runs, then per DOF e_<dof>_mean, _std, _min, _max and abs_e_<dof>_max.
  std::string csv() const;

 private:
  struct Row {
    double t = 0.0;
    std::size_t n = 0;
    std::array<double, 3> mean{}, m2{}, min{}, max{}, abs_max{};
  };
  std::vector<Row> rows_;
  std::size_t runs_ = 0;
};

}  // namespace usv
