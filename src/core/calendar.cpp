#include "core/calendar.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace floes {
namespace {

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

// Days from 1970-01-01 for the proleptic Gregorian calendar (H. Hinnant's algorithm).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

void civil_from_days(std::int64_t z, int& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2));
}

const int kMonthDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
const std::int64_t kGregorianEpoch = days_from_civil(1, 1, 1);

}  // namespace

Calendar parse_calendar(const std::string& n) {
  if (n == "standard" || n == "gregorian" || n == "proleptic_gregorian") return Calendar::Standard;
  if (n == "noleap" || n == "365_day") return Calendar::NoLeap;
  if (n == "360_day") return Calendar::Day360;
  throw Error("calendar '" + n + "' is not supported; use standard, noleap or 360_day");
}

std::string calendar_name(Calendar c) {
  switch (c) {
    case Calendar::Standard: return "standard";
    case Calendar::NoLeap: return "noleap";
    case Calendar::Day360: return "360_day";
  }
  return "standard";
}

int days_in_month(int year, int month, Calendar c) {
  if (c == Calendar::Day360) return 30;
  if (month == 2 && c == Calendar::Standard && is_leap(year)) return 29;
  return kMonthDays[month - 1];
}

double seconds_per_year(Calendar c) {
  switch (c) {
    case Calendar::Standard: return 365.2425 * 86400.0;
    case Calendar::NoLeap: return 365.0 * 86400.0;
    case Calendar::Day360: return 360.0 * 86400.0;
  }
  return 365.0 * 86400.0;
}

DateTime parse_datetime(const std::string& text) {
  DateTime d;
  char sep = ' ';
  int n = std::sscanf(text.c_str(), "%d-%d-%d%c%d:%d:%lf", &d.year, &d.month, &d.day, &sep,
                      &d.hour, &d.minute, &d.second);
  const bool ok = (n == 3 || n == 7 || (n == 6 && (d.second = 0) == 0)) &&
                  (n == 3 || sep == ' ' || sep == 'T') && d.month >= 1 && d.month <= 12 &&
                  d.day >= 1 && d.day <= 31 && d.hour >= 0 && d.hour < 24 && d.minute >= 0 &&
                  d.minute < 60 && d.second >= 0 && d.second < 61;
  if (!ok) {
    throw Error("date '" + text + "' is not of the form YYYY-MM-DD or YYYY-MM-DD HH:MM:SS");
  }
  if (n == 3) d.hour = d.minute = 0, d.second = 0;
  return d;
}

std::string format_datetime(const DateTime& d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d %02d:%02d:%02d", d.year, d.month, d.day, d.hour,
                d.minute, static_cast<int>(std::floor(d.second)));
  return buf;
}

std::int64_t day_number(const DateTime& d, Calendar c) {
  switch (c) {
    case Calendar::Standard: return days_from_civil(d.year, d.month, d.day) - kGregorianEpoch;
    case Calendar::NoLeap: {
      std::int64_t n = static_cast<std::int64_t>(d.year - 1) * 365;
      for (int m = 1; m < d.month; ++m) n += kMonthDays[m - 1];
      return n + d.day - 1;
    }
    case Calendar::Day360:
      return static_cast<std::int64_t>(d.year - 1) * 360 + (d.month - 1) * 30 + d.day - 1;
  }
  return 0;
}

double seconds_between(const DateTime& ref, const DateTime& d, Calendar c) {
  const double days = static_cast<double>(day_number(d, c) - day_number(ref, c));
  return days * 86400.0 + (d.hour - ref.hour) * 3600.0 + (d.minute - ref.minute) * 60.0 +
         (d.second - ref.second);
}

DateTime add_seconds(const DateTime& ref, double seconds, Calendar c) {
  const double ref_sod = ref.hour * 3600.0 + ref.minute * 60.0 + ref.second;
  const double total = ref_sod + seconds;
  std::int64_t days = static_cast<std::int64_t>(std::floor(total / 86400.0));
  double sod = total - static_cast<double>(days) * 86400.0;
  if (sod >= 86400.0) {  // round-off at a day boundary
    sod -= 86400.0;
    ++days;
  }
  const std::int64_t dn = day_number(ref, c) + days;
  DateTime out;
  if (c == Calendar::Standard) {
    civil_from_days(dn + kGregorianEpoch, out.year, out.month, out.day);
  } else {
    const int ylen = c == Calendar::NoLeap ? 365 : 360;
    std::int64_t y = dn >= 0 ? dn / ylen : (dn - ylen + 1) / ylen;
    int doy = static_cast<int>(dn - y * ylen);
    out.year = static_cast<int>(y + 1);
    out.month = 1;
    while (doy >= days_in_month(out.year, out.month, c)) {
      doy -= days_in_month(out.year, out.month, c);
      ++out.month;
    }
    out.day = doy + 1;
  }
  out.hour = static_cast<int>(sod / 3600.0);
  out.minute = static_cast<int>((sod - out.hour * 3600.0) / 60.0);
  out.second = sod - out.hour * 3600.0 - out.minute * 60.0;
  return out;
}

}  // namespace floes
