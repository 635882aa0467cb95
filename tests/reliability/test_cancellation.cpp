// Progress and cancellation: each long computation reports counts that only
// grow to their total, gives the same result whether it reports or not, and
// stops with Cancelled when its progress callback asks it to.
#include "test_support.h"

#include <polyblend/base/Progress.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/hierarchy/verify_hierarchy.h>
#include <polyblend/io/poly.h>

#include <gtest/gtest.h>

#include <utility>
#include <vector>

using namespace polyblend;
using namespace polyblend_test;

namespace {

using Hierarchy = Compatible_hierarchy_2<Epick_hierarchy_traits>;

// Records every report; asks to stop at report number `stop_at` (from 1).
struct Recorder {
  std::vector<std::pair<std::size_t, std::size_t>> reports;
  std::size_t stop_at = 0;

  Progress callback() {
    return [this](std::size_t done, std::size_t total) {
      reports.emplace_back(done, total);
      return reports.size() != stop_at;
    };
  }
};

const std::vector<std::vector<Epick::Point_2>>& shapes() {
  static const auto set = load_set<Epick>("paper-bird-donkey-n200");
  return set;
}

}  // namespace

TEST(Cancellation, TheConstructionReportsAliveVerticesAndStopsWhenAsked) {
  Recorder recorder;
  Compatible_hierarchy_options options;
  options.progress = recorder.callback();
  const Hierarchy reported(shapes(), options);
  const Hierarchy quiet(shapes());
  EXPECT_EQ(reported.topology().triangles(), quiet.topology().triangles());
  EXPECT_EQ(reported.all_points(), quiet.all_points());
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_EQ(recorder.reports.back(), (std::pair<std::size_t, std::size_t>{3, 200}));
  for (const auto& [alive, input] : recorder.reports) EXPECT_EQ(input, 200u);

  Recorder stopper;
  stopper.stop_at = 1;
  options.progress = stopper.callback();
  EXPECT_THROW(Hierarchy(shapes(), options), Cancelled);
  EXPECT_EQ(stopper.reports.size(), 1u);
}

TEST(Cancellation, VerificationCountsEventsThenLevelsAndStopsWhenAsked) {
  const Hierarchy h(shapes());
  Recorder recorder;
  Verification_options options;
  options.progress = recorder.callback();
  const Verification_result result = verify_hierarchy(h, options);
  ASSERT_TRUE(result) << result.message();
  const std::size_t steps = h.topology().events().size() + static_cast<std::size_t>(result.level_count + 1);
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_EQ(recorder.reports.back(), (std::pair<std::size_t, std::size_t>{steps, steps}));
  for (std::size_t k = 1; k < recorder.reports.size(); ++k) {
    EXPECT_LE(recorder.reports[k - 1].first, recorder.reports[k].first);
    EXPECT_EQ(recorder.reports[k].second, steps);
  }
  for (std::size_t stop_at : {std::size_t{1}, recorder.reports.size()}) {
    Recorder stopper;
    stopper.stop_at = stop_at;
    options.progress = stopper.callback();
    EXPECT_THROW(verify_hierarchy(h, options), Cancelled) << stop_at;
  }
}

TEST(Cancellation, TheTurningDistanceReportsShiftsSweptAndStopsWhenAsked) {
  const std::vector<std::string> files = set_files("paper-bird-donkey-n200");
  const Polygon_2d a = read_poly(files[0]), b = read_poly(files[1]);
  Recorder recorder;
  const Turning_distance_result reported = turning_function_distance_details(a, b, recorder.callback());
  const Turning_distance_result quiet = turning_function_distance_details(a, b);
  EXPECT_EQ(reported.distance, quiet.distance);
  EXPECT_EQ(reported.shift, quiet.shift);
  ASSERT_FALSE(recorder.reports.empty());
  EXPECT_EQ(recorder.reports.back(), (std::pair<std::size_t, std::size_t>{1000, 1000}));
  for (std::size_t k = 1; k < recorder.reports.size(); ++k)
    EXPECT_LE(recorder.reports[k - 1].first, recorder.reports[k].first);
  Recorder stopper;
  stopper.stop_at = 1;
  EXPECT_THROW(turning_function_distance_details(a, b, stopper.callback()), Cancelled);
}
