// The real-time kernels (IK, Jacobian, FK, statics, workspace checks) must never touch the heap.
//
// This binary replaces every global operator new with a counting version, and on Linux with
// static libraries also wraps malloc & co. at link time (Eigen allocates with malloc). Counting
// is "armed" only around the pure calls under test: gtest itself allocates, so every EXPECT runs
// after disarming.
#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include "../test_support/general_robots.hpp"
#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/series_writer.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "test_support/builtin_models.hpp"

namespace cdpr {
namespace {

std::atomic<bool> g_armed{false};
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

void note_new() {
  if (g_armed.load(std::memory_order_relaxed)) g_new_calls.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

// Called from the malloc wrappers below, which have C linkage.
void note_malloc() {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace cdpr

// ---- malloc wrappers (linked with --wrap=SYMBOL: calls to SYMBOL land in __wrap_SYMBOL) ----

#ifdef CDPR_WRAP_MALLOC
extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t count, std::size_t size);
void* __real_realloc(void* ptr, std::size_t size);
void* __real_aligned_alloc(std::size_t alignment, std::size_t size);
int __real_posix_memalign(void** ptr, std::size_t alignment, std::size_t size);

void* __wrap_malloc(std::size_t size) {
  cdpr::note_malloc();
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t count, std::size_t size) {
  cdpr::note_malloc();
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* ptr, std::size_t size) {
  cdpr::note_malloc();
  return __real_realloc(ptr, size);
}
void* __wrap_aligned_alloc(std::size_t alignment, std::size_t size) {
  cdpr::note_malloc();
  return __real_aligned_alloc(alignment, size);
}
int __wrap_posix_memalign(void** ptr, std::size_t alignment, std::size_t size) {
  cdpr::note_malloc();
  return __real_posix_memalign(ptr, alignment, size);
}
}  // extern "C"
#endif

// ---- global operator new / delete replacements ----
// They go straight to the raw allocator (bypassing the malloc wrappers), so one operator new is
// counted once, as a new.

namespace {

void* raw_malloc(std::size_t size) {
#ifdef CDPR_WRAP_MALLOC
  return __real_malloc(size);
#else
  return std::malloc(size);
#endif
}

void* raw_aligned_alloc(std::size_t alignment, std::size_t size) {
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
#ifdef CDPR_WRAP_MALLOC
  return __real_aligned_alloc(alignment, rounded);
#else
  return std::aligned_alloc(alignment, rounded);
#endif
}

// The standard loop: retry through the new-handler, else throw.
void* allocate(std::size_t size) {
  cdpr::note_new();
  if (size == 0) size = 1;  // new(0) must return a unique pointer
  for (;;) {
    if (void* p = raw_malloc(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  cdpr::note_new();
  if (size == 0) size = 1;
  const auto align = static_cast<std::size_t>(alignment);
  for (;;) {
    if (void* p = raw_aligned_alloc(align, size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocate_aligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocate_aligned(size, alignment);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return allocate_aligned(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return allocate_aligned(size, alignment);
  } catch (...) {
    return nullptr;
  }
}

// Every block above came from malloc or aligned_alloc, so free releases all of them.
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace cdpr {
namespace {

struct AllocCounts {
  long new_calls{0};
  long malloc_calls{0};
  [[nodiscard]] long total() const { return new_calls + malloc_calls; }
};

void arm() {
  g_new_calls.store(0);
  g_malloc_calls.store(0);
  g_armed.store(true);
}

AllocCounts disarm() {
  g_armed.store(false);
  return {g_new_calls.load(), g_malloc_calls.load()};
}

// Stores through a volatile pointer make a block escape, so the compiler cannot elide the
// allocation of a positive control.
const void* volatile g_escape = nullptr;

// ---- positive controls: the counter must see allocations, or the zero checks mean nothing ----

TEST(AllocCounter, CountsVectorAllocation) {
  arm();
  {
    std::vector<double> v(100, 1.0);
    g_escape = v.data();
  }
  const AllocCounts counts = disarm();
  EXPECT_GE(counts.new_calls, 1);
}

TEST(AllocCounter, CountsArrayNothrowAndAlignedNew) {
  struct alignas(64) Overaligned {
    double x[8];
  };
  arm();
  double* array = new double[16];
  g_escape = array;
  delete[] array;
  int* nothrow = new (std::nothrow) int(3);
  g_escape = nothrow;
  delete nothrow;
  auto* aligned = new Overaligned();
  g_escape = aligned;
  delete aligned;
  const AllocCounts counts = disarm();
  EXPECT_EQ(counts.new_calls, 3);
}

TEST(AllocCounter, CountsAllocationInsideTheLibrary) {
  arm();
  const std::vector<std::string> names = io::builtin_model_names();
  g_escape = names.data();
  const AllocCounts counts = disarm();
  EXPECT_GE(counts.new_calls, 1);
  EXPECT_FALSE(names.empty());
}

#ifdef CDPR_WRAP_MALLOC
TEST(AllocCounter, CountsEigenDynamicStorage) {
  arm();
  {
    Eigen::VectorXd v = Eigen::VectorXd::Constant(64, 2.0);
    g_escape = v.data();
  }
  const AllocCounts counts = disarm();
  EXPECT_GE(counts.malloc_calls, 1);
}
#endif

// ---- the kernels under test ----

constexpr std::size_t kNumSamples = 64;
constexpr int kRepeats = 8;  // calls per kernel and model = kNumSamples * kRepeats

// Inputs prepared before arming, for one model.
struct Inputs {
  std::array<Vec3, kNumSamples> positions;
  std::array<Vec3, kNumSamples> velocities;
  std::array<Vec3, kNumSamples> angles;   // theta of each position
  std::array<Vec3, kNumSamples> guesses;  // a few millimetres off: FK warm start
};

Inputs make_inputs(const RobotModel& model) {
  const Box& box = model.box();
  const Vec3 lower(0.1 * box.d, 0.1 * box.s, -0.85 * box.v);
  const Vec3 span(0.8 * box.d, 0.8 * box.s, 0.75 * box.v);
  Inputs in;
  for (std::size_t k = 0; k < kNumSamples; ++k) {
    const double t = static_cast<double>(k);
    // Fractional parts of multiples of irrational steps: an even spread over the region.
    const Vec3 u(std::fmod(0.5 + t * 0.7548776662, 1.0), std::fmod(0.5 + t * 0.5698402910, 1.0),
                 std::fmod(0.5 + t * 0.4301597090, 1.0));
    in.positions.at(k) = lower + span.cwiseProduct(u);
    in.velocities.at(k) = Vec3(std::cos(0.3 * t), std::sin(0.5 * t), 0.2 * std::cos(t));
    in.angles.at(k) = winch_angles(model, in.positions.at(k));
    in.guesses.at(k) = in.positions.at(k) + Vec3(2e-3, -1e-3, 1.5e-3) * std::cos(0.9 * t);
  }
  return in;
}

// A kernel runs one function over all samples and returns a checksum of the results, which
// keeps the calls live and is checked after disarming.
using Kernel = double (*)(const RobotModel&, const Inputs&);

struct NamedKernel {
  const char* name;
  Kernel run;
};

template <typename F>
double for_samples(F&& f) {
  double sum = 0.0;
  for (int r = 0; r < kRepeats; ++r) {
    for (std::size_t k = 0; k < kNumSamples; ++k) sum += f(k);
  }
  return sum;
}

const std::array<NamedKernel, 15> kKernels{{
    {"inverse_kinematics",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const InverseKinematicsResult ik = inverse_kinematics(m, in.positions[k]);
         return ik.winch_angles.sum() + ik.jacobian.sum();
       });
     }},
    {"winch_angles",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) { return winch_angles(m, in.positions[k]).sum(); });
     }},
    {"jacobian",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) { return jacobian(m, in.positions[k]).sum(); });
     }},
    {"seed_adapted_jacobian",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples(
           [&](std::size_t k) { return seed_adapted_jacobian(m, in.positions[k]).sum(); });
     }},
    {"jacobian_dot_times_velocity",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         return jacobian_dot_times_velocity(m, in.positions[k], in.velocities[k]).sum();
       });
     }},
    {"forward_kinematics(warm)",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const FkResult fk = forward_kinematics(m, in.angles[k], in.guesses[k]);
         return fk.position.sum() + fk.residual;
       });
     }},
    {"forward_kinematics(cold)",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const FkResult fk = forward_kinematics(m, in.angles[k]);
         return fk.position.sum() + fk.residual;
       });
     }},
    {"statics(exact)",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const StaticsResult s = statics(m, in.positions[k], Vec3::Zero(), MomentMapping::kExact);
         return s.winch_torques.sum() + s.tensions.sum();
       });
     }},
    {"statics(seed_adapted)",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const StaticsResult s =
             statics(m, in.positions[k], Vec3(1.0, -2.0, 0.5), MomentMapping::kSeedAdapted);
         return s.winch_torques.sum() + s.tensions.sum();
       });
     }},
    {"statics(model mapping)",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const StaticsResult s = statics(m, in.positions[k]);
         return s.winch_torques.sum() + s.tensions.sum();
       });
     }},
    {"moment_map",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         return moment_map(m, in.positions[k], MomentMapping::kSeedAdapted).sum();
       });
     }},
    {"check_workspace",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         return check_workspace(m, in.positions[k]).in_workspace() ? 1.0 : 0.0;
       });
     }},
    {"inside_box",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples(
           [&](std::size_t k) { return inside_box(m, in.positions[k]) ? 1.0 : 0.0; });
     }},
    {"segment_lengths",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) { return segment_lengths(m, in.positions[k]).sum(); });
     }},
    {"conditioning",
     [](const RobotModel& m, const Inputs& in) {
       return for_samples([&](std::size_t k) {
         const JacobianConditioning c = conditioning(jacobian(m, in.positions[k]));
         return c.determinant + c.condition_number;
       });
     }},
}};

// The models are loaded once, on first use, never while armed.
const std::vector<RobotModel>& builtin_models() {
  static const std::vector<RobotModel> models = [] {
    std::vector<RobotModel> out;
    for (const std::string& name : test::point_mass_builtin_names()) {
      out.push_back(io::load_model(name));
    }
    return out;
  }();
  return models;
}

class KernelAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelAllocation, KernelsDoNotAllocate) {
  const std::vector<RobotModel>& models = builtin_models();
  const auto it = std::find_if(models.begin(), models.end(),
                               [&](const RobotModel& m) { return m.name() == GetParam(); });
  ASSERT_NE(it, models.end());
  const RobotModel& model = *it;
  const Inputs inputs = make_inputs(model);

  std::array<AllocCounts, kKernels.size()> counts{};
  std::array<double, kKernels.size()> checksums{};
  for (std::size_t i = 0; i < kKernels.size(); ++i) {
    arm();
    checksums[i] = kKernels[i].run(model, inputs);
    counts[i] = disarm();
  }

  for (std::size_t i = 0; i < kKernels.size(); ++i) {
    EXPECT_EQ(counts[i].total(), 0)
        << kKernels[i].name << " on " << model.name() << ": " << counts[i].new_calls
        << " operator new and " << counts[i].malloc_calls << " malloc calls in "
        << kNumSamples * kRepeats << " calls";
    // The condition number may be +inf at a singular pose, but never NaN.
    EXPECT_FALSE(std::isnan(checksums[i])) << kKernels[i].name << " on " << model.name();
  }
}

// gtest names allow only alphanumerics and '_'.
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace_if(
      name.begin(), name.end(),
      [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(BuiltinModels, KernelAllocation,
                         ::testing::ValuesIn(test::point_mass_builtin_names()), test_name);

// The general robot's kernels (issue 11): geometry, tension distribution and pose solver on
// the IPAnema-like 8-cable robot, a 12-cable one and a 4-cable suspended body.
TEST(GeneralRobotAllocation, KernelsDoNotAllocate) {
  const CableSet eight = test::ipanema_like();
  const CableSet twelve = test::twelve_cables();
  const CableSet hanging = test::suspended_four();
  std::array<Pose, kNumSamples> poses;
  std::array<CableVector, kNumSamples> lengths;
  std::array<Pose, kNumSamples> guesses;
  for (std::size_t k = 0; k < kNumSamples; ++k) {
    const double t = static_cast<double>(k);
    const Vec6 x = (Vec6() << 0.3 * std::sin(t), 0.2 * std::cos(1.3 * t), 0.2 * std::sin(0.7 * t),
                    0.2 * std::cos(t), 0.15 * std::sin(2.1 * t), 0.25 * std::cos(0.4 * t))
                       .finished();
    poses.at(k) = pose_from_xyz_rpy(x);
    lengths.at(k) = cable_lengths(eight, poses.at(k));
    guesses.at(k) = integrate(poses.at(k), Vec6::Constant(0.02), 1.0);
  }
  const Vec6 weight = (Vec6() << 0, 0, -98.1, 0, 0, 0).finished();
  const Vec6 twist = (Vec6() << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6).finished();
  const Pose hanging_ref{Vec3(0, 0, 0.5), Quat::Identity()};
  const CableVector hanging_lengths = cable_lengths(hanging, hanging_ref);
  PoseSolveOptions hanging_options;
  hanging_options.weight = {Vec3(0, 0, -196.2), Vec3(0.05, 0.0, -0.2)};

  arm();
  double sum = 0.0;
  for (int r = 0; r < kRepeats; ++r) {
    for (std::size_t k = 0; k < kNumSamples; ++k) {
      const CableState s8 = cable_state(eight, poses[k]);
      sum += s8.structure.sum() + cable_rates(s8, twist).acceleration_bias.sum();
      sum += cable_wrench_jacobian(s8, s8.lengths).sum();
      sum +=
          distribute_tensions(s8.structure, weight, 10, 250, TensionMethod::kExact).tensions.sum();
      sum += distribute_tensions(s8.structure, weight, 10, 250, TensionMethod::kClosedForm)
                 .tensions.sum();
      const CableState s12 = cable_state(twelve, poses[k]);
      sum +=
          distribute_tensions(s12.structure, weight, 10, 150, TensionMethod::kExact).tensions.sum();
      sum += distribute_tensions(s8.structure, weight, 10, 150, TensionMethod::kExact, 3)
                 .tensions.sum();
      sum += pose_from_lengths(eight, lengths[k], guesses[k], Vec6::Zero()).pose.position.sum();
    }
    sum += pose_from_lengths(hanging, hanging_lengths, hanging_ref, Vec6::Zero(), hanging_options)
               .tensions.sum();
  }
  const AllocCounts counts = disarm();
  EXPECT_EQ(counts.total(), 0) << counts.new_calls << " operator new and " << counts.malloc_calls
                               << " malloc calls";
  EXPECT_TRUE(std::isfinite(sum));
}

// The simulator's step loop does not allocate: a run allocates the same, fixed number of times
// (the sample buffer, reserved once) whatever its length.
TEST(SimulationAllocation, StepLoopDoesNotAllocate) {
  const io::Scenario scenario = io::load_scenario("cpr-a");
  auto allocations = [&](double duration, IntegratorKind kind) {
    SimulationSettings s = scenario.settings;
    s.duration = duration;
    s.integrator.kind = kind;
    arm();
    const SimulationResult r =
        simulate(*scenario.model, scenario.drives, scenario.trajectory, scenario.disturbance, s);
    const AllocCounts counts = disarm();
    EXPECT_EQ(r.status, SimulationStatus::kCompleted);
    return counts.total();
  };
  for (const IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kDopri5}) {
    const long short_run = allocations(0.5, kind);
    const long long_run = allocations(3.5, kind);
    EXPECT_EQ(short_run, long_run) << "allocations grow with the number of steps";
    EXPECT_LE(long_run, 2) << "only the sample buffer should be allocated";
  }
}

// The streaming writer formats a row into its fixed block buffer: no heap allocation per row
// (a 1 MiB block is flushed several times over the 3000 rows).
TEST(SimulationAllocation, TimeseriesWriterRowDoesNotAllocate) {
  const io::Scenario scenario = io::load_scenario("cpr-a");
  SimulationSettings s = scenario.settings;
  s.duration = 0.01;
  const SimulationResult r =
      simulate(*scenario.model, scenario.drives, scenario.trajectory, scenario.disturbance, s);
  ASSERT_FALSE(r.samples.empty());
  std::string pattern = (std::filesystem::temp_directory_path() / "cdpr-alloc-XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  {
    io::TimeseriesWriter writer(pattern, *scenario.model);
    arm();
    for (int k = 0; k < 3000; ++k)
      writer.write(r.samples[static_cast<std::size_t>(k) % r.samples.size()]);
    const AllocCounts counts = disarm();
    EXPECT_EQ(counts.total(), 0) << counts.new_calls << " operator new and " << counts.malloc_calls
                                 << " malloc calls for 3000 rows";
    EXPECT_GT(writer.close().bytes, io::SeriesFile::kBufferSize);
  }
  std::filesystem::remove_all(pattern);
}

// Trajectory sampling, used every control tick, is allocation-free.
TEST(SimulationAllocation, TrajectorySampleDoesNotAllocate) {
  const io::Scenario scenario = io::load_scenario("cpr-b");
  double sum = 0.0;
  arm();
  for (int k = 0; k < 4000; ++k) sum += scenario.trajectory.sample(1e-3 * k).position.x();
  const AllocCounts counts = disarm();
  EXPECT_EQ(counts.total(), 0);
  EXPECT_GT(sum, 0.0);
}

// n points spread over a frame box (a fixed pseudo-random walk, the same every run).
std::vector<Vec3> box_walk(const Box& b, int n) {
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const double t = 0.37 * k;
    points.emplace_back(b.d * (0.5 + 0.45 * std::sin(t)), b.s * (0.5 + 0.45 * std::cos(1.3 * t)),
                        -b.v * (0.5 + 0.45 * std::sin(0.7 * t)));
  }
  return points;
}

// The workspace grid's per-point classification (kinematic, closure LP, exact tension
// distribution per wrench-box vertex) touches no heap, routed or not, bounded or not.
TEST(WorkspaceAllocation, ClassifyDoesNotAllocate) {
  for (const std::string name : {"ipanema1", "cpr-a", "rscpr"}) {
    const CableRobot robot = io::load_cable_robot(name);
    for (const bool bounded : {true, false}) {
      WrenchWorkspaceOptions o;
      if (robot.is_rigid_body()) {
        o.wrench_half_widths << 20.0, 20.0, 20.0, 2.0, 2.0, 2.0;
      } else {
        o.wrench_half_widths << 20.0, 20.0, 20.0, 0.0, 0.0, 0.0;
      }
      if (!bounded) o.max_tension = std::numeric_limits<double>::infinity();
      const WrenchWorkspaceEvaluator ev(robot, o);
      const std::vector<Vec3> points = box_walk(robot.box(), 200);
      int feasible = 0, kinematic = 0;
      arm();
      for (const Vec3& p : points) {
        const WrenchWorkspacePoint pt = ev.classify(p);
        feasible += pt.wrench_feasible ? 1 : 0;
        kinematic += pt.kinematic ? 1 : 0;
      }
      const AllocCounts counts = disarm();
      EXPECT_EQ(counts.total(), 0) << name << ": " << counts.new_calls << " operator new and "
                                   << counts.malloc_calls << " malloc calls for 200 points";
      EXPECT_GT(kinematic, 0) << name;
      EXPECT_GE(kinematic, feasible) << name << ": a wrench-feasible point is kinematic";
    }
  }
}

// The actuator criterion at a point on the general plant (ipanema1 on its scenario's drives:
// plant_inverse_dynamics with the exact tension distribution at every instant, and the closed
// form where it is infeasible) and on the RobotModel path (cpr-a-maxon) touches no heap.
TEST(WorkspaceAllocation, ActuatorCriterionDoesNotAllocate) {
  for (const std::string name : {"ipanema1", "cpr-a-maxon"}) {
    const io::Scenario sc = io::load_scenario(name);
    const io::AnyModel any = io::parse_any_model(sc.model_text, name);
    WrenchWorkspaceOptions o;
    o.wrench_half_widths(1) = 20.0;
    o.actuators = WrenchWorkspaceOptions::Actuators{};
    o.actuators->task.speed = 0.5;
    o.actuators->task.acceleration = 20.0;  // brisk: the tensions leave their bounds somewhere
    if (sc.model) {
      o.actuators->model = &*sc.model;
      o.actuators->drives = sc.drives;
    } else {
      o.actuators->robot_drives = sc.robot_drives;
    }
    const WrenchWorkspaceEvaluator ev(any.robot, o);
    const std::vector<Vec3> points = box_walk(any.robot.box(), 100);
    int checked = 0, tension = 0;
    arm();
    for (const Vec3& p : points) {
      const WrenchWorkspacePoint pt = ev.classify(p);
      checked += pt.wrench_feasible ? 1 : 0;
      tension += pt.actuator_limit == ActuatorLimit::kCableTension ? 1 : 0;
    }
    const AllocCounts counts = disarm();
    EXPECT_EQ(counts.total(), 0) << name << ": " << counts.new_calls << " operator new and "
                                 << counts.malloc_calls << " malloc calls for 100 points";
    EXPECT_GT(checked, 0) << name;
    if (!sc.model) {
      EXPECT_GT(tension, 0) << name;
    }
  }
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

// The online generator (issue 14) runs every control period: an update, a sample and the
// advance to the next tick touch no heap, nor does the whole Tracker tick (placement, gimbal),
// nor a closed-loop run with it beyond what the run without it allocates.
TEST(TrackingAllocation, GeneratorUpdateDoesNotAllocate) {
  const io::Scenario scenario = io::load_scenario("track-player");
  ASSERT_TRUE(scenario.tracking);
  const TrackingSettings& settings = scenario.tracking->settings;
  OnlineTrajectory generator(settings.limits, Vec3(1.0, 1.0, -0.6));
  Tracker tracker(scenario.tracking->track, settings);
  double sum = 0.0;
  arm();
  for (int k = 0; k < 20000; ++k) {
    const double t = 1e-3 * k;
    const double s = std::sin(0.7 * t), c = std::cos(1.3 * t);
    generator.update(Vec3(1.3 + 0.6 * s, 1.0 + 0.4 * c, -0.6), Vec3(0.42 * c, -0.52 * s, 0.0));
    sum += generator.sample(5e-4)[0].v;
    generator.advance(1e-3);
    tracker.control_tick(t);
    tracker.observe(t, tracker.sample(t).position, Vec3::Zero());
    sum += tracker.gimbal(t)[0];
  }
  const AllocCounts counts = disarm();
  EXPECT_EQ(counts.total(), 0) << counts.new_calls << " operator new and " << counts.malloc_calls
                               << " malloc calls";
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(TrackingAllocation, ClosedLoopRunDoesNotAllocatePerStep) {
  const io::Scenario scenario = io::load_scenario("track-player");
  auto allocations = [&](double duration) {
    SimulationSettings s = scenario.settings;
    s.duration = duration;
    Tracker tracker(scenario.tracking->track, scenario.tracking->settings);
    arm();
    const SimulationResult r =
        simulate(*scenario.model, scenario.drives, scenario.trajectory, scenario.disturbance, s,
                 RunHooks{nullptr, nullptr, &tracker});
    const AllocCounts counts = disarm();
    EXPECT_EQ(r.status, SimulationStatus::kCompleted);
    return counts.total();
  };
  const long short_run = allocations(0.5);
  const long long_run = allocations(3.0);
  EXPECT_EQ(short_run, long_run) << "allocations grow with the number of steps";
  EXPECT_LE(long_run, 2) << "only the sample buffer should be allocated";
}

}  // namespace
}  // namespace cdpr
