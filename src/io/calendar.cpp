#include "io/calendar.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace floes {

std::int64_t days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

void civil_from_days(std::int64_t z, int& year, int& month, int& day) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  year = static_cast<int>(static_cast<std::int64_t>(yoe) + era * 400 + (month <= 2));
}

CivilTime parse_date(const std::string& text, const std::string& context) {
  CivilTime t;
  int n = 0;
  double sec = 0;
  char sep = 0;
  const int got = std::sscanf(text.c_str(), "%d-%d-%d%c%d:%d:%lf%n", &t.year, &t.month, &t.day,
                              &sep, &t.hour, &t.minute, &sec, &n);
  const bool ok_date = got >= 3;
  const bool ok_time = got == 3 || (got >= 6 && (sep == ' ' || sep == 'T'));
  if (!ok_date || !ok_time || t.month < 1 || t.month > 12 || t.day < 1 || t.day > 31 ||
      t.hour < 0 || t.hour > 23 || t.minute < 0 || t.minute > 59 || sec < 0 || sec >= 61)
    throw Error(context + ": '" + text +
                "' is not a date; write YYYY-MM-DD or YYYY-MM-DD HH:MM:SS (e.g. 2000-01-01)");
  int y, m, d;
  civil_from_days(days_from_civil(t.year, t.month, t.day), y, m, d);
  if (y != t.year || m != t.month || d != t.day)
    throw Error(context + ": '" + text + "' is not a calendar date (day out of range)");
  t.second = got >= 7 ? sec : 0.0;
  return t;
}

std::string format_date(const CivilTime& t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d %02d:%02d:%02d", t.year, t.month, t.day, t.hour,
                t.minute, static_cast<int>(std::floor(t.second)));
  return buf;
}

CivilTime add_seconds(const CivilTime& ref, double seconds) {
  const double total = static_cast<double>(days_from_civil(ref.year, ref.month, ref.day)) * 86400.0 +
                       ref.hour * 3600.0 + ref.minute * 60.0 + ref.second + seconds;
  // Round to a microsecond so that interval ends land on whole seconds.
  const double t = std::round(total * 1e6) / 1e6;
  const double days = std::floor(t / 86400.0);
  double rem = t - days * 86400.0;
  CivilTime c;
  civil_from_days(static_cast<std::int64_t>(days), c.year, c.month, c.day);
  c.hour = static_cast<int>(rem / 3600.0);
  rem -= c.hour * 3600.0;
  c.minute = static_cast<int>(rem / 60.0);
  c.second = rem - c.minute * 60.0;
  return c;
}

double seconds_between(const CivilTime& ref, const CivilTime& t) {
  const auto abs = [](const CivilTime& c) {
    return static_cast<double>(days_from_civil(c.year, c.month, c.day)) * 86400.0 +
           c.hour * 3600.0 + c.minute * 60.0 + c.second;
  };
  return abs(t) - abs(ref);
}

}  // namespace floes
