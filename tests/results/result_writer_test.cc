// The HDF5 result writer, fed a synthetic run (no solver): layout, shapes, units, values and
// the rule that result.h5 only appears once complete.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "server/results/hdf5_writer.h"
#include "server/results/result_metadata.h"
#include "server/results/run_job.h"
#include "server/results/summary_fields.h"
#include "tests/results/h5_reader.h"
#include "tests/results/synthetic_run.h"

namespace slopesph::results {
namespace {

namespace fs = std::filesystem;
using testing::H5Reader;
using testing::SyntheticSize;

class ResultWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("slopesph-writer-") + info->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_synthetic(SyntheticSize size,
                           const Summary& summary = testing::synthetic_summary()) {
    const Scenario scenario = testing::synthetic_scenario();
    const fs::path path = dir_ / "result.h5";
    Hdf5ResultWriter writer(path, scenario, R"({"name": "synthetic"})");
    testing::feed_synthetic_run(writer, scenario, size);
    writer.finish(summary);
    return path;
  }

  fs::path dir_;
};

using Shape = std::vector<std::size_t>;

// The /energy series by name (docs/results-format.md), and the member of Energies each holds.
struct EnergySeries {
  const char* name;
  double (*value)(const Energies&);
};
const EnergySeries kEnergySeries[] = {
    {"kinetic", [](const Energies& e) { return e.kinetic; }},
    {"strain", [](const Energies& e) { return e.strain; }},
    {"gravity_work", [](const Energies& e) { return e.gravity_work; }},
    {"base_work", [](const Energies& e) { return e.base_work; }},
    {"plastic", [](const Energies& e) { return e.plastic; }},
    {"rayleigh", [](const Energies& e) { return e.rayleigh; }},
    {"viscosity", [](const Energies& e) { return e.viscosity; }},
    {"artificial_stress_work", [](const Energies& e) { return e.artificial_stress_work; }},
    {"boundary_work", [](const Energies& e) { return e.boundary_work; }},
    {"pore_pressure_work", [](const Energies& e) { return e.pore_pressure_work; }},
    {"side_dashpot_work", [](const Energies& e) { return e.side_dashpot_work; }},
    {"side_stress_work", [](const Energies& e) { return e.side_stress_work; }},
    {"base_dashpot_work", [](const Energies& e) { return e.base_dashpot_work; }},
    {"damped", [](const Energies& e) { return e.rayleigh + e.viscosity; }},
};

TEST_F(ResultWriterTest, WritesEveryDocumentedPathWithItsShape) {
  const SyntheticSize size{7, 3, 11};
  H5Reader file(write_synthetic(size));
  const std::size_t n = size.particles, t = size.samples;
  EXPECT_EQ(file.shape("/particles/position"), (Shape{n, 2}));
  EXPECT_EQ(file.shape("/particles/kind"), (Shape{n}));
  EXPECT_EQ(file.shape("/particles/material"), (Shape{n}));
  EXPECT_EQ(file.shape("/particles/vertex_index"), (Shape{n}));
  for (const char* frame : {"/frames/000000", "/frames/000001", "/frames/000002"}) {
    const std::string f = frame;
    EXPECT_EQ(file.shape(f + "/position"), (Shape{n, 2}));
    EXPECT_EQ(file.shape(f + "/velocity"), (Shape{n, 2}));
    EXPECT_EQ(file.shape(f + "/displacement"), (Shape{n, 2}));
    EXPECT_EQ(file.shape(f + "/velocity_xyz"), (Shape{n, 3}));
    EXPECT_EQ(file.shape(f + "/displacement_xyz"), (Shape{n, 3}));
    EXPECT_EQ(file.shape(f + "/stress"), (Shape{n, 4}));
    for (const char* component : {"/stress_xx", "/stress_yy", "/stress_zz", "/stress_xy"}) {
      EXPECT_EQ(file.shape(f + component), (Shape{n}));
    }
    EXPECT_EQ(file.shape(f + "/plastic_strain"), (Shape{n}));
    EXPECT_EQ(file.shape(f + "/failed"), (Shape{n}));
    EXPECT_EQ(file.shape(f + "/pore_pressure"), (Shape{n}));
    EXPECT_TRUE(file.has_attribute(f, "time_s"));
  }
  EXPECT_FALSE(file.exists("/frames/000003"));
  for (const char* monitor : {"/monitors/crest", "/monitors/toe"}) {
    const std::string m = monitor;
    EXPECT_EQ(file.shape(m + "/time_s"), (Shape{t}));
    EXPECT_EQ(file.shape(m + "/displacement"), (Shape{t, 2}));
    EXPECT_EQ(file.shape(m + "/velocity"), (Shape{t, 2}));
    EXPECT_EQ(file.shape(m + "/acceleration"), (Shape{t, 2}));
  }
  EXPECT_EQ(file.shape("/input_motion/time_s"), (Shape{t}));
  EXPECT_EQ(file.shape("/input_motion/acceleration"), (Shape{t}));
  EXPECT_EQ(file.shape("/energy/time_s"), (Shape{t}));
  for (const EnergySeries& series : kEnergySeries) {
    EXPECT_EQ(file.shape(std::string("/energy/") + series.name), (Shape{t})) << series.name;
  }
  EXPECT_EQ(file.shape("/summary/warnings"), (Shape{2}));
  EXPECT_EQ(file.shape("/summary/slip_surface"), (Shape{3, 2}));
}

TEST_F(ResultWriterTest, EveryDatasetHasAKnownUnitsAttribute) {
  H5Reader file(write_synthetic({5, 2, 4}));
  const std::vector<std::string> paths = file.dataset_paths();
  // 4 particle + 2 frames x 13 + 2 monitors x 4 + 2 input motion + 15 energy datasets, and
  // /summary/warnings and /summary/slip_surface.
  EXPECT_EQ(paths.size(), 57u);
  const std::vector<std::string> known = {"m", "m/s", "Pa", "1", "s", "m/s^2", "J/m"};
  for (const std::string& path : paths) {
    ASSERT_TRUE(file.has_attribute(path, "units")) << path;
    const std::string units = file.string_attribute(path, "units");
    EXPECT_NE(std::find(known.begin(), known.end(), units), known.end()) << path << ": " << units;
  }
  EXPECT_EQ(file.string_attribute("/frames/000001/stress", "units"), "Pa");
  EXPECT_EQ(file.string_attribute("/frames/000001/pore_pressure", "units"), "Pa");
  EXPECT_EQ(file.string_attribute("/monitors/crest/acceleration", "units"), "m/s^2");
  for (const EnergySeries& series : kEnergySeries) {
    EXPECT_EQ(file.string_attribute(std::string("/energy/") + series.name, "units"), "J/m")
        << series.name;
  }
  EXPECT_EQ(file.string_attribute("/summary/warnings", "units"), "1");
  EXPECT_EQ(file.string_attribute("/summary/slip_surface", "units"), "m");
}

TEST_F(ResultWriterTest, FrameValuesAndTimesRoundTrip) {
  const SyntheticSize size{6, 3, 5};
  H5Reader file(write_synthetic(size));
  const std::vector<double> stress = file.doubles("/frames/000002/stress");
  ASSERT_EQ(stress.size(), size.particles * 4);
  for (std::size_t i = 0; i < size.particles; ++i) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(stress[i * 4 + static_cast<std::size_t>(c)], testing::synthetic_value(2, i, 6 + c));
    }
  }
  const std::vector<double> stress_xy = file.doubles("/frames/000002/stress_xy");
  ASSERT_EQ(stress_xy.size(), size.particles);
  for (std::size_t i = 0; i < size.particles; ++i) EXPECT_EQ(stress_xy[i], stress[i * 4 + 3]);
  const std::vector<double> vertex_index = file.doubles("/particles/vertex_index");
  for (std::size_t i = 0; i < size.particles; ++i) {
    EXPECT_EQ(vertex_index[i], static_cast<double>(i));
  }
  const std::vector<double> velocity3 = file.doubles("/frames/000001/velocity_xyz");
  EXPECT_EQ(velocity3[3 * 4 + 1], testing::synthetic_value(1, 4, 3));
  EXPECT_EQ(velocity3[3 * 4 + 2], 0.0);
  const std::vector<std::uint8_t> failed = file.bytes("/frames/000001/failed");
  EXPECT_EQ(failed[2], 1);  // (frame + particle) % 2
  for (std::size_t f = 0; f < size.frames; ++f) {
    const std::string group = "/frames/00000" + std::to_string(f);
    EXPECT_EQ(file.double_attribute(group, "time_s"), testing::synthetic_frame_time(f));
  }
  const std::vector<double> kinds = file.doubles("/particles/kind");
  EXPECT_EQ(kinds[0], 1.0);  // boundary
  EXPECT_EQ(kinds[1], 0.0);  // soil
}

TEST_F(ResultWriterTest, SeriesAreBufferedInSampleOrder) {
  H5Reader file(write_synthetic({4, 1, 9}));
  const std::vector<double> time = file.doubles("/energy/time_s");
  ASSERT_EQ(time.size(), 9u);
  EXPECT_TRUE(std::is_sorted(time.begin(), time.end()));
  const std::vector<double> toe = file.doubles("/monitors/toe/displacement");
  EXPECT_DOUBLE_EQ(toe[2 * 8], 2.0 * time[8]);  // monitor 2: u = (2 t, -2 t)
  EXPECT_DOUBLE_EQ(toe[2 * 8 + 1], -2.0 * time[8]);
  EXPECT_DOUBLE_EQ(file.doubles("/input_motion/acceleration")[8], 6.0 * time[8]);
}

TEST_F(ResultWriterTest, EnergySeriesHoldEveryMemberOfEnergies) {
  const SyntheticSize size{4, 1, 9};
  H5Reader file(write_synthetic(size));
  for (const EnergySeries& series : kEnergySeries) {
    const std::vector<double> values = file.doubles(std::string("/energy/") + series.name);
    ASSERT_EQ(values.size(), size.samples) << series.name;
    for (std::size_t i = 0; i < size.samples; ++i) {
      // Sums of two doubles, written and read unchanged: exact.
      EXPECT_EQ(values[i], series.value(testing::synthetic_energies(i))) << series.name << i;
    }
  }
  EXPECT_DOUBLE_EQ(file.doubles("/energy/boundary_work")[8], 9.08);  // the k-th member is k + t
}

TEST_F(ResultWriterTest, MetadataDescribesTheRun) {
  H5Reader file(write_synthetic({3, 1, 2}));
  EXPECT_EQ(file.string_attribute("/metadata", "format_version"), kFormatVersion);
  EXPECT_EQ(file.string_attribute("/metadata", "code_version"), code_version());
  EXPECT_EQ(file.string_attribute("/metadata", "scenario"), R"({"name": "synthetic"})");
  EXPECT_EQ(file.string_attribute("/metadata", "units"),
            "SI; stress tension positive; plane strain");
  EXPECT_EQ(file.string_attribute("/metadata", "gravity_ramp"), "quarter-sine");
  for (const char* name :
       {"kernel", "gradient", "rayleigh_alpha_1_s", "rayleigh_beta_s", "artificial_viscosity_alpha",
        "artificial_viscosity_beta", "artificial_stress", "base_motion"}) {
    EXPECT_TRUE(file.has_attribute("/metadata", name)) << name;
  }
}

TEST_F(ResultWriterTest, SummaryAttributesMatchTheSummaryTable) {
  H5Reader file(write_synthetic({3, 1, 2}));
  const Summary summary = testing::synthetic_summary();
  const std::vector<SummaryField> fields = summary_fields(summary);
  EXPECT_EQ(file.attribute_names("/summary").size(), fields.size());
  EXPECT_EQ(file.double_attribute("/summary", "crest_displacement_x_m"), 1.25);
  EXPECT_EQ(file.integer_attribute("/summary", "failed_particles"), 17);
  EXPECT_EQ(file.integer_attribute("/summary", "slip_surface_formed"), 1);
  EXPECT_EQ(file.integer_attribute("/summary", "sheared_particles_1pct"), 40);
  EXPECT_EQ(file.double_attribute("/summary", "sheared_area_1pct_m2"), 160.0);
  EXPECT_EQ(file.integer_attribute("/summary", "sheared_particles_10pct"), 9);
  EXPECT_EQ(file.double_attribute("/summary", "sheared_area_10pct_m2"), 36.0);
  EXPECT_EQ(file.double_attribute("/summary", "slip_surface_wall_clearance_m"), 12.75);
  EXPECT_EQ(file.double_attribute("/summary", "slip_surface_left_exit_x_m"), 30.5);
  EXPECT_EQ(file.double_attribute("/summary", "slip_surface_right_exit_y_m"), 50.0);
  EXPECT_EQ(file.integer_attribute("/summary", "gravity_steps"), 1234);
  EXPECT_EQ(file.double_attribute("/summary", "highest_frequency_rad_s"), 2538.5);
  EXPECT_EQ(file.double_attribute("/summary", "energy_work_in_j_per_m"), 100.0);
  EXPECT_EQ(file.double_attribute("/summary", "energy_stored_j_per_m"), 30.0);
  EXPECT_EQ(file.double_attribute("/summary", "energy_dissipated_j_per_m"), 68.0);
  EXPECT_EQ(file.double_attribute("/summary", "energy_balance_error"), 0.02);
  EXPECT_EQ(file.double_attribute("/summary", "gravity_loading_damping_j_per_m"), 12.5);
}

TEST_F(ResultWriterTest, SlipSurfaceIsAnNx2DatasetInMetres) {
  H5Reader file(write_synthetic({3, 1, 2}));
  EXPECT_EQ(file.shape("/summary/slip_surface"), (Shape{3, 2}));
  EXPECT_EQ(file.string_attribute("/summary/slip_surface", "units"), "m");
  EXPECT_EQ(file.doubles("/summary/slip_surface"),
            (std::vector<double>{30.5, 10.0, 55.123456, 6.987654, 87.25, 50.0}));
}

TEST_F(ResultWriterTest, NoSlipSurfaceIsAnEmptyDataset) {
  Summary standing = testing::synthetic_summary();
  standing.slip_surface.clear();
  H5Reader file(write_synthetic({3, 1, 2}, standing));
  EXPECT_EQ(file.shape("/summary/slip_surface"), (Shape{0, 2}));
}

TEST_F(ResultWriterTest, WarningsAreRecordsOfCodeAndMessage) {
  H5Reader file(write_synthetic({3, 1, 2}));
  const H5Reader::TextRecords warnings = file.text_records("/summary/warnings");
  EXPECT_EQ(warnings.members, (std::vector<std::string>{"code", "message"}));
  const std::vector<Warning> expected = testing::synthetic_summary().warnings;
  ASSERT_EQ(warnings.rows.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(warnings.rows[i], (std::vector<std::string>{expected[i].code, expected[i].message}));
  }
}

TEST_F(ResultWriterTest, ARunWithoutWarningsHasAnEmptyWarningsDataset) {
  Summary quiet = testing::synthetic_summary();
  quiet.warnings.clear();
  H5Reader file(write_synthetic({3, 1, 2}, quiet));
  EXPECT_EQ(file.shape("/summary/warnings"), (Shape{0}));
  EXPECT_EQ(file.text_records("/summary/warnings").members,
            (std::vector<std::string>{"code", "message"}));
}

TEST(SummaryJson, ListsTheWarningsFirstThenEveryFieldOfTheTable) {
  const Summary summary = testing::synthetic_summary();
  const auto document = nlohmann::ordered_json::parse(summary_to_json(summary));
  ASSERT_TRUE(document.is_object());
  EXPECT_EQ(document.begin().key(), "warnings");
  const nlohmann::ordered_json expected_warnings = {
      {{"code", "energy_balance"},
       {"message", "the energy account closes to 2 % (work in 100 J/m, out 98 J/m)"}},
      {{"code", "csph_fallbacks"},
       {"message", "3 particle-steps fell back to the plain SPH gradient (det M \u2248 0)"}}};
  EXPECT_EQ(document.at("warnings"), expected_warnings);
  const std::vector<SummaryField> fields = summary_fields(summary);
  const std::vector<std::string> identity = {"job_id", "scenario_name", "tags", "code_version",
                                             "format_version"};
  EXPECT_EQ(document.size(), 1 + identity.size() + fields.size() + std::size(kSummaryPolylines));
  EXPECT_EQ(document.at("energy_work_in_j_per_m").get<double>(), 100.0);
  EXPECT_EQ(document.at("energy_stored_j_per_m").get<double>(), 30.0);
  EXPECT_EQ(document.at("energy_dissipated_j_per_m").get<double>(), 68.0);
  EXPECT_EQ(document.at("energy_balance_error").get<double>(), 0.02);
  EXPECT_EQ(document.at("gravity_loading_damping_j_per_m").get<double>(), 12.5);
  EXPECT_EQ(document.at("failed_particles").get<std::int64_t>(), 17);
  EXPECT_EQ(document.at("sheared_particles_1pct").get<std::int64_t>(), 40);
  EXPECT_EQ(document.at("sheared_area_10pct_m2").get<double>(), 36.0);
  EXPECT_EQ(document.at("slip_surface_wall_clearance_m").get<double>(), 12.75);
  // The identity follows the warnings, then the table, then the polylines.
  auto key = std::next(document.begin());
  for (const std::string& name : identity) {
    ASSERT_NE(key, document.end());
    EXPECT_EQ(key.key(), name);
    ++key;
  }
  for (const SummaryField& field : fields) {
    ASSERT_NE(key, document.end());
    EXPECT_EQ(key.key(), field.name);
    ++key;
  }
  ASSERT_NE(key, document.end());
  EXPECT_EQ(key.key(), "slip_surface_m");
}

TEST(SummaryJson, SlipSurfaceIsXYPairsRoundedToTheMillimetre) {
  const auto document =
      nlohmann::ordered_json::parse(summary_to_json(testing::synthetic_summary()));
  EXPECT_EQ(document.at("slip_surface_m"),
            nlohmann::ordered_json::parse("[[30.5, 10.0], [55.123, 6.988], [87.25, 50.0]]"));
  Summary standing = testing::synthetic_summary();
  standing.slip_surface.clear();
  standing.slip_surface_wall_clearance = std::numeric_limits<double>::quiet_NaN();
  const auto none = nlohmann::ordered_json::parse(summary_to_json(standing));
  EXPECT_EQ(none.at("slip_surface_m"), nlohmann::ordered_json::array());
  EXPECT_TRUE(none.at("slip_surface_wall_clearance_m").is_null());
}

TEST(SummaryJson, SaysWhichJobScenarioAndCodeMadeIt) {
  const SummaryIdentity identity = summary_identity(
      "0123abcd", R"({"name": "slope 7", "tags": {"site": "A-3", "run": "2"}, "geometry": {}})");
  const auto document =
      nlohmann::ordered_json::parse(summary_to_json(testing::synthetic_summary(), identity));
  EXPECT_EQ(document.at("job_id"), "0123abcd");
  EXPECT_EQ(document.at("scenario_name"), "slope 7");
  EXPECT_EQ(document.at("tags"), nlohmann::ordered_json::parse(R"({"run": "2", "site": "A-3"})"));
  EXPECT_EQ(document.at("format_version"), kFormatVersion);
  EXPECT_EQ(document.at("code_version"), code_version());
  // From the command line there is no job: null, not an empty string that looks like an id.
  const auto cli = nlohmann::ordered_json::parse(summary_to_json(testing::synthetic_summary()));
  EXPECT_TRUE(cli.at("job_id").is_null());
}

TEST(SummaryJson, NumbersKeepSixSignificantDigits) {
  Summary summary = testing::synthetic_summary();
  summary.crest_displacement = 6.351234567890123;
  summary.energy.work_in = 177023456.78901;
  summary.energy.balance_error = 8.91234567e-5;
  const auto document = nlohmann::ordered_json::parse(summary_to_json(summary));
  EXPECT_EQ(document.at("crest_displacement_m").get<double>(), 6.35123);
  EXPECT_EQ(document.at("energy_work_in_j_per_m").get<double>(), 177023000.0);
  EXPECT_EQ(document.at("energy_balance_error").get<double>(), 8.91235e-5);
  // The text itself has no long tails: shortest round-trip form of the rounded double.
  EXPECT_NE(summary_to_json(summary).find("\"crest_displacement_m\": 6.35123,"), std::string::npos);
}

TEST(SummaryJson, AQuietRunStillStartsWithAnEmptyWarningsList) {
  Summary quiet = testing::synthetic_summary();
  quiet.warnings.clear();
  const auto document = nlohmann::ordered_json::parse(summary_to_json(quiet));
  EXPECT_EQ(document.begin().key(), "warnings");
  EXPECT_EQ(document.at("warnings"), nlohmann::ordered_json::array());
}

TEST_F(ResultWriterTest, ResultAppearsOnlyWhenFinished) {
  const Scenario scenario = testing::synthetic_scenario();
  const fs::path path = dir_ / "result.h5";
  Hdf5ResultWriter writer(path, scenario, "{}");
  EXPECT_EQ(writer.temporary_path(), dir_ / "result.h5.tmp");
  EXPECT_TRUE(fs::exists(writer.temporary_path()));
  testing::feed_synthetic_run(writer, scenario, {5, 2, 3});
  EXPECT_FALSE(fs::exists(path));
  writer.finish(testing::synthetic_summary());
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(writer.temporary_path()));
}

TEST_F(ResultWriterTest, EmptySeriesAreStillChunkedDatasets) {
  H5Reader file(write_synthetic({5, 1, 0}));
  EXPECT_EQ(file.shape("/energy/time_s"), (Shape{0}));
  EXPECT_EQ(file.shape("/monitors/crest/displacement"), (Shape{0, 2}));
  EXPECT_EQ(file.string_attribute("/energy/kinetic", "units"), "J/m");
  EXPECT_EQ(file.shape("/energy/boundary_work"), (Shape{0}));
}

TEST_F(ResultWriterTest, AbandonedWriterLeavesNoFile) {
  const Scenario scenario = testing::synthetic_scenario();
  {
    Hdf5ResultWriter writer(dir_ / "result.h5", scenario, "{}");
    testing::feed_synthetic_run(writer, scenario, {5, 2, 3});
  }  // a cancelled run: no finish()
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ResultWriterTest, RejectsAFrameOfTheWrongSize) {
  const Scenario scenario = testing::synthetic_scenario();
  Hdf5ResultWriter writer(dir_ / "result.h5", scenario, "{}");
  testing::feed_synthetic_run(writer, scenario, {5, 0, 0});
  const std::vector<Vec2> three(3, Vec2::Zero());
  const std::vector<Stress> stress(5);
  const std::vector<double> strain(5, 0.0);
  const std::vector<std::uint8_t> failed(5, 0);
  EXPECT_THROW(writer.on_frame({0.0, &three, &three, &three, &stress, &strain, &failed}),
               std::logic_error);
}

TEST_F(ResultWriterTest, UnwritableFolderIsAnErrorBeforeTheRun) {
  EXPECT_THROW(
      Hdf5ResultWriter(dir_ / "missing" / "result.h5", testing::synthetic_scenario(), "{}"),
      std::runtime_error);
}

// The service writes several results at once; the serial HDF5 library must not see two callers.
TEST_F(ResultWriterTest, ConcurrentWritersProduceCompleteFiles) {
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w) {
    workers.emplace_back([this, w] {
      const Scenario scenario = testing::synthetic_scenario();
      Hdf5ResultWriter writer(dir_ / ("result" + std::to_string(w) + ".h5"), scenario, "{}");
      testing::feed_synthetic_run(writer, scenario, {200, 6, 50});
      writer.finish(testing::synthetic_summary());
    });
  }
  for (std::thread& worker : workers) worker.join();
  for (int w = 0; w < 4; ++w) {
    H5Reader file(dir_ / ("result" + std::to_string(w) + ".h5"));
    EXPECT_EQ(file.shape("/frames/000005/stress"), (Shape{200, 4}));
  }
}

TEST(MonitorGroupName, FallsBackToTheIndexForUnusableNames) {
  EXPECT_EQ(monitor_group_name("crest", 0), "crest");
  EXPECT_EQ(monitor_group_name("a/b", 2), "monitor_2");
  EXPECT_EQ(monitor_group_name("", 1), "monitor_1");
  EXPECT_EQ(monitor_group_name(".", 3), "monitor_3");
}

}  // namespace
}  // namespace slopesph::results
