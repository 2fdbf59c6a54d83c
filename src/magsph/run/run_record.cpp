#include "magsph/run/run_record.hpp"

#include <time.h>

#include <cstdint>
#include <ctime>
#include <filesystem>

#include <toml++/toml.h>

namespace magsph {
namespace {

/// Seconds since the epoch of "2024-05-01T12:00:00Z" (UTC, as run.toml writes it).
std::optional<double> utc_seconds(const toml::table& record, std::string_view key) {
  const auto text = record[key].value<std::string>();
  std::tm tm{};
  if (!text || strptime(text->c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm) == nullptr)
    return std::nullopt;
  return static_cast<double>(timegm(&tm));
}

} // namespace

RunRecord read_run_record(const std::string& dir) {
  RunRecord r;
  const std::filesystem::path path = std::filesystem::path(dir) / "run.toml";
  if (!std::filesystem::exists(path))
    return r;
  toml::table record;
  try {
    record = toml::parse_file(path.string());
  } catch (const toml::parse_error&) {
    return r;
  }
  r.status = record["status"].value_or(std::string());
  r.invocations = static_cast<int>(record["invocations"].value_or(std::int64_t{0}));
  if (const auto total = record["wall_seconds_total"].value<double>()) {
    r.wall_seconds = *total;
    return r;
  }
  const auto start = utc_seconds(record, "start"), end = utc_seconds(record, "end");
  if (start && end)
    r.wall_seconds = *end - *start;
  return r;
}

} // namespace magsph
