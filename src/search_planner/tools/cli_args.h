#pragma once
// Strict command-line value parsing shared by the search_planner CLIs.

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace search_planner
{
namespace cli
{
/// The value following flag argv[i] (advances i); throws std::invalid_argument naming the flag.
inline std::string needValue(int& i, int argc, char** argv)
{
  const std::string flag = argv[i];
  if (i + 1 >= argc)
    throw std::invalid_argument(flag + ": missing value");
  return argv[++i];
}

/// Parses a whole string as a finite double; throws std::invalid_argument naming the flag.
inline double parseDouble(const std::string& flag, const std::string& s)
{
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !(v == v) || v > 1e308 || v < -1e308)
    throw std::invalid_argument(flag + ": malformed number '" + s + "'");
  return v;
}

/// Parses a whole string as an integer in [lo, hi]; throws naming the flag.
inline long long parseInt(const std::string& flag, const std::string& s, long long lo, long long hi)
{
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw std::invalid_argument(flag + ": malformed integer '" + s + "'");
  if (v < lo || v > hi)
    throw std::invalid_argument(flag + ": " + s + " outside [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  return v;
}
}  // namespace cli
}  // namespace search_planner
