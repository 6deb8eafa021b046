#pragma once
// Model dates: seconds since a reference date in a CF calendar ("standard" = proleptic
// Gregorian, "noleap" = 365_day, "360_day").
#include <cstdint>
#include <string>

namespace floes {

enum class Calendar { Standard, NoLeap, Day360 };

struct DateTime {
  int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
  double second = 0;
};

Calendar parse_calendar(const std::string& name);  // throws ConfigError-free floes::Error
std::string calendar_name(Calendar c);              // CF name: "standard", "noleap", "360_day"
/// Parse "YYYY-MM-DD", "YYYY-MM-DD HH:MM:SS" or "YYYY-MM-DDTHH:MM:SS"; throws floes::Error.
DateTime parse_datetime(const std::string& text);
std::string format_datetime(const DateTime& d);  // "YYYY-MM-DD HH:MM:SS"
/// Days from 0001-01-01 (day 0) to the date at 00:00, in the calendar.
std::int64_t day_number(const DateTime& d, Calendar c);
/// Seconds from `ref` to `d`.
double seconds_between(const DateTime& ref, const DateTime& d, Calendar c);
/// The date `seconds` after `ref`.
DateTime add_seconds(const DateTime& ref, double seconds, Calendar c);
int days_in_month(int year, int month, Calendar c);
double seconds_per_year(Calendar c);  // 365.2425, 365 or 360 days

}  // namespace floes
