#include "magsph/io/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "magsph/core/error.hpp"
#include "magsph/io/hdf5_file.hpp"
#include "magsph/version.hpp"

namespace magsph {
namespace {

namespace fs = std::filesystem;
constexpr std::int64_t kFormat = 1;

void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
    throw IoError(fmt::format("cannot open {} to sync it", path));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0)
    throw IoError(fmt::format("fsync of {} failed", path));
}

template <class T, class F> std::vector<T> column(const DynamicState& s, F get) {
  std::vector<T> out;
  out.reserve(s.bodies.size());
  for (const auto& b : s.bodies)
    out.push_back(get(b));
  return out;
}

} // namespace

void write_checkpoint(const Simulation& sim, const std::string& dir,
                      const std::string& config_text) {
  const DynamicState s = sim.dynamic_state();
  const std::string final_path = (fs::path(dir) / "checkpoint.h5").string();
  const std::string tmp = final_path + ".tmp";
  {
    Hdf5File f = Hdf5File::create(tmp);
    f.write_attribute("/", "format", kFormat);
    f.write_attribute("/", "magsph_version", std::string(kVersion));
    f.write_attribute("/", "git_commit", std::string(kGitCommit));
    f.write_attribute("/", "config", config_text);
    f.write_attribute("/", "step", s.step);
    f.write_attribute("/", "time", s.time);
    f.write_attribute("/", "particles", static_cast<std::int64_t>(s.x.size()));
    f.write_attribute("/", "bodies", static_cast<std::int64_t>(s.bodies.size()));
    f.write_dataset("/particles/x", std::span<const Vec3>(s.x));
    f.write_dataset("/particles/v", std::span<const Vec3>(s.v));
    f.write_dataset("/particles/a", std::span<const Vec3>(s.a));
    f.write_dataset("/particles/id", std::span<const std::int64_t>(s.id));
    if (!s.d.empty()) // densities integrated by continuity
      f.write_dataset("/particles/d", std::span<const double>(s.d));
    if (!s.row_split.empty()) // where the pair passes cut the rows among the threads
      f.write_dataset("/run/row_split", std::span<const std::int64_t>(s.row_split));
    using B = DynamicState::Body;
    auto vec = [&](const char* name, auto get) {
      const auto data = column<Vec3>(s, get);
      f.write_dataset(std::string("/bodies/") + name, std::span<const Vec3>(data));
    };
    vec("position", [](const B& b) { return b.position; });
    vec("velocity", [](const B& b) { return b.velocity; });
    vec("angular_velocity", [](const B& b) { return b.angular_velocity; });
    vec("angular_momentum", [](const B& b) { return b.angular_momentum; });
    vec("force", [](const B& b) { return b.force; });
    vec("torque", [](const B& b) { return b.torque; });
    const auto q = column<Quat4>(s, [](const B& b) { return Quat4(b.orientation); });
    f.write_dataset("/bodies/orientation", std::span<const Quat4>(q));
    f.write_attribute("/", "complete", std::int64_t{1});
    f.flush();
    f.close();
  }
  fsync_path(tmp);
  if (fs::exists(final_path))
    fs::rename(final_path, (fs::path(dir) / "checkpoint.prev.h5"));
  fs::rename(tmp, final_path);
  fsync_path(dir);
}

LoadedCheckpoint read_checkpoint_file(const std::string& path) {
  LoadedCheckpoint out;
  out.path = path;
  const Hdf5File f = Hdf5File::open_read(path);
  if (!f.has_attribute("/", "complete") || f.read_attribute<std::int64_t>("/", "complete") != 1)
    throw IoError(fmt::format("{}: incomplete checkpoint", path));
  if (f.read_attribute<std::int64_t>("/", "format") != kFormat)
    throw IoError(fmt::format("{}: unknown checkpoint format", path));
  out.config = f.read_attribute<std::string>("/", "config");
  DynamicState& s = out.state;
  s.step = f.read_attribute<std::int64_t>("/", "step");
  s.time = f.read_attribute<double>("/", "time");
  s.x = f.read_dataset<Vec3>("/particles/x");
  s.v = f.read_dataset<Vec3>("/particles/v");
  s.a = f.read_dataset<Vec3>("/particles/a");
  if (f.has("/particles/id")) // the slot order; absent in checkpoints of 2026-12-13 and before
    s.id = f.read_dataset<std::int64_t>("/particles/id");
  if (f.has("/particles/d")) // only runs with fluid.density = "continuity" write it
    s.d = f.read_dataset<double>("/particles/d");
  if (f.has("/run/row_split")) // absent in checkpoints of 2026-12-15 and before
    s.row_split = f.read_dataset<std::int64_t>("/run/row_split");
  const auto n = static_cast<std::size_t>(f.read_attribute<std::int64_t>("/", "particles"));
  if (s.x.size() != n || s.v.size() != n || s.a.size() != n ||
      (!s.id.empty() && s.id.size() != n) || (!s.d.empty() && s.d.size() != n))
    throw IoError(fmt::format("{}: particle arrays of the wrong length", path));
  const auto position = f.read_dataset<Vec3>("/bodies/position");
  const auto velocity = f.read_dataset<Vec3>("/bodies/velocity");
  const auto omega = f.read_dataset<Vec3>("/bodies/angular_velocity");
  const auto momentum = f.read_dataset<Vec3>("/bodies/angular_momentum");
  const auto force = f.read_dataset<Vec3>("/bodies/force");
  const auto torque = f.read_dataset<Vec3>("/bodies/torque");
  const auto orientation = f.read_dataset<Quat4>("/bodies/orientation");
  const auto nb = static_cast<std::size_t>(f.read_attribute<std::int64_t>("/", "bodies"));
  for (const std::size_t size : {position.size(), velocity.size(), omega.size(), momentum.size(),
                                 force.size(), torque.size(), orientation.size()})
    if (size != nb)
      throw IoError(fmt::format("{}: body arrays of the wrong length", path));
  for (std::size_t b = 0; b < nb; ++b)
    s.bodies.push_back(
        {position[b], velocity[b], omega[b], momentum[b], force[b], torque[b], orientation[b]});
  return out;
}

LoadedCheckpoint read_checkpoint(const std::string& dir) {
  const std::string newest = (fs::path(dir) / "checkpoint.h5").string();
  const std::string previous = (fs::path(dir) / "checkpoint.prev.h5").string();
  std::string why;
  try {
    return read_checkpoint_file(newest);
  } catch (const IoError& e) {
    why = e.what();
  }
  if (!fs::exists(previous))
    throw IoError(fmt::format("no usable checkpoint in {}: {}", dir, why));
  LoadedCheckpoint out;
  try {
    out = read_checkpoint_file(previous);
  } catch (const IoError& e) {
    throw IoError(fmt::format("no usable checkpoint in {}: {}; and {}", dir, why, e.what()));
  }
  out.warning = fmt::format("{} is unusable ({}); resuming from {}", newest, why, previous);
  return out;
}

} // namespace magsph
