#include <catch2/catch.hpp>

#include <memory>
#include <stdexcept>
#include <vector>

#include "usvtrack/core/disturbance_sum.hpp"

using namespace usv;

namespace {
class Constant final : public Disturbance {
 public:
  Constant(Vec3 f, std::vector<std::string> names) : f_(f), names_(std::move(names)) {}
  Vec3 force(double, const Vec3&, const Vec3&) const override { return f_; }
  std::vector<std::string> signal_names() const override { return names_; }
  void signals(double t, const Vec3&, const Vec3&, double* out) const override {
    for (std::size_t i = 0; i < names_.size(); ++i) out[i] = f_[0] + t + static_cast<double>(i);
  }
  Diagnostics diagnostics() const override { return {{Diagnostic::About::realisation, names_.front(), f_[0]}}; }

 private:
  Vec3 f_;
  std::vector<std::string> names_;
};
}  // namespace

TEST_CASE("a sum of disturbances adds their loads and puts their channels and diagnostics side by side") {
  std::vector<std::unique_ptr<Disturbance>> parts;
  parts.push_back(std::make_unique<Constant>(Vec3{1, 2, 3}, std::vector<std::string>{"a", "b"}));
  parts.push_back(std::make_unique<Constant>(Vec3{10, 20, 30}, std::vector<std::string>{"c"}));
  const DisturbanceSum sum(std::move(parts));
  CHECK(sum.force(0.0, Vec3::Zero(), Vec3::Zero()) == Vec3{11, 22, 33});
  CHECK(sum.signal_names() == std::vector<std::string>{"a", "b", "c"});
  double out[3];
  sum.signals(0.5, Vec3::Zero(), Vec3::Zero(), out);
  CHECK(out[0] == 1.5);
  CHECK(out[1] == 2.5);
  CHECK(out[2] == 10.5);
  REQUIRE(sum.diagnostics().size() == 2);
  CHECK(sum.diagnostics()[1].name == "c");
}

TEST_CASE("a sum of disturbances refuses two parts that name the same channel") {
  std::vector<std::unique_ptr<Disturbance>> parts;
  parts.push_back(std::make_unique<Constant>(Vec3{1, 2, 3}, std::vector<std::string>{"a"}));
  parts.push_back(std::make_unique<Constant>(Vec3{1, 2, 3}, std::vector<std::string>{"a"}));
  CHECK_THROWS_WITH(DisturbanceSum(std::move(parts)), Catch::Contains("'a'"));
  CHECK_THROWS_AS(DisturbanceSum({}), std::invalid_argument);
}
