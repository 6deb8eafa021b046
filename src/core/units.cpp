#include "core/units.hpp"

#include <udunits2.h>

#include <memory>
#include <mutex>

#include "core/error.hpp"

namespace floes {
namespace {

struct UnitSystem {
  ut_system* system = nullptr;
  UnitSystem() {
    ut_set_error_message_handler(ut_ignore);
    system = ut_read_xml(nullptr);
  }
  ~UnitSystem() { ut_free_system(system); }
};

ut_system* unit_system() {
  static UnitSystem instance;
  if (instance.system == nullptr) {
    throw Error("UDUNITS-2 could not read its unit database (install libudunits2-data, or set "
                "UDUNITS2_XML_PATH)");
  }
  return instance.system;
}

std::mutex& unit_mutex() {
  static std::mutex m;
  return m;
}

using UnitPtr = std::unique_ptr<ut_unit, decltype(&ut_free)>;

UnitPtr parse(const std::string& s) {
  std::string text = s.empty() ? std::string("1") : s;
  return UnitPtr(ut_parse(unit_system(), text.c_str(), UT_UTF8), &ut_free);
}

}  // namespace

bool units_convertible(const std::string& from, const std::string& to) {
  std::lock_guard<std::mutex> lock(unit_mutex());
  UnitPtr a = parse(from), b = parse(to);
  return a && b && ut_are_convertible(a.get(), b.get()) != 0;
}

UnitConversion unit_conversion(const std::string& from, const std::string& to,
                               const std::string& context) {
  std::lock_guard<std::mutex> lock(unit_mutex());
  UnitPtr a = parse(from);
  if (!a) throw Error(context + ": unit '" + from + "' is not a valid UDUNITS-2 unit");
  UnitPtr b = parse(to);
  if (!b) throw Error(context + ": unit '" + to + "' is not a valid UDUNITS-2 unit");
  if (ut_are_convertible(a.get(), b.get()) == 0) {
    throw Error(context + ": unit '" + from + "' cannot be converted to '" + to +
                "'; give the value in " + to + " or a compatible unit");
  }
  cv_converter* cv = ut_get_converter(a.get(), b.get());
  UnitConversion c;
  c.offset = cv_convert_double(cv, 0.0);
  c.scale = cv_convert_double(cv, 1.0) - c.offset;
  cv_free(cv);
  return c;
}

}  // namespace floes
