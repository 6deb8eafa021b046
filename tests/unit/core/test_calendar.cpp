#include <gtest/gtest.h>

#include "core/calendar.hpp"
#include "core/error.hpp"

using namespace floes;

TEST(Calendar, SecondsBetweenKnownDates) {
  const DateTime a = parse_datetime("2000-01-01"), b = parse_datetime("2001-03-01 06:00:00");
  EXPECT_DOUBLE_EQ(seconds_between(a, b, Calendar::Standard), (366.0 + 31 + 28) * 86400 + 21600);
  EXPECT_DOUBLE_EQ(seconds_between(a, b, Calendar::NoLeap), (365.0 + 31 + 28) * 86400 + 21600);
  EXPECT_DOUBLE_EQ(seconds_between(a, b, Calendar::Day360), (360.0 + 60) * 86400 + 21600);
}

TEST(Calendar, AddSecondsRoundTrips) {
  const DateTime ref = parse_datetime("1999-12-31T18:00:00");
  for (Calendar c : {Calendar::Standard, Calendar::NoLeap, Calendar::Day360}) {
    for (double s : {0.0, 3600.0, 86400.0 * 59.5, 86400.0 * 800 + 17.0}) {
      const DateTime d = add_seconds(ref, s, c);
      EXPECT_NEAR(seconds_between(ref, d, c), s, 1e-6) << calendar_name(c) << " " << s;
    }
  }
  EXPECT_EQ(format_datetime(add_seconds(ref, 6 * 3600.0 + 60 * 86400.0, Calendar::Standard)),
            "2000-03-01 00:00:00");
  EXPECT_EQ(format_datetime(add_seconds(ref, 6 * 3600.0 + 59 * 86400.0, Calendar::NoLeap)),
            "2000-03-01 00:00:00");
}

TEST(Calendar, BadInputIsAnError) {
  EXPECT_THROW(parse_datetime("2000/01/01"), Error);
  EXPECT_THROW(parse_calendar("julian"), Error);
}
