#pragma once
// Proleptic Gregorian calendar arithmetic for output time axes and file splitting.
// Model time is seconds since a reference date (io.reference_date).
#include <cstdint>
#include <string>

namespace floes {

struct CivilTime {
  int year = 2000, month = 1, day = 1;  // month 1..12, day 1..31
  int hour = 0, minute = 0;
  double second = 0.0;
};

/// Days since 1970-01-01 of a civil date (proleptic Gregorian; H. Hinnant's algorithm).
std::int64_t days_from_civil(int year, int month, int day);
/// Civil date of a day count since 1970-01-01.
void civil_from_days(std::int64_t days, int& year, int& month, int& day);

/// Parse "YYYY-MM-DD", "YYYY-MM-DD HH:MM[:SS]" or "YYYY-MM-DDTHH:MM[:SS]"; throws
/// floes::Error naming `context` when malformed.
CivilTime parse_date(const std::string& text, const std::string& context);
/// "YYYY-MM-DD HH:MM:SS".
std::string format_date(const CivilTime& t);
/// The civil time `seconds` after `reference`.
CivilTime add_seconds(const CivilTime& reference, double seconds);
/// Seconds from `reference` to the civil time `t` (may be negative).
double seconds_between(const CivilTime& reference, const CivilTime& t);

}  // namespace floes
