#include "server/core/rfc3339_time.h"

#include <cstdio>
#include <ctime>

namespace dacrt::server {

std::string format_rfc3339(std::chrono::system_clock::time_point time) {
  using namespace std::chrono;
  const auto since_epoch = duration_cast<microseconds>(time.time_since_epoch());
  // floor, so a time before 1970 still gets microseconds in 0..999999
  const auto seconds = floor<std::chrono::seconds>(since_epoch);
  const long long micros = (since_epoch - seconds).count();
  const std::time_t t = std::time_t(seconds.count());
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[64];  // room for any year the compiler can imagine
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, micros);
  return text;
}

std::string rfc3339_now() { return format_rfc3339(std::chrono::system_clock::now()); }

}  // namespace dacrt::server
