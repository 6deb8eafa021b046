#pragma once
// Physical constants (SI units). PHYSICS.md sections 3 and 6.
namespace floes::constants {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 9.80616;            // m s-2
inline constexpr double kEarthOmega = 7.292e-5;        // Earth's rotation rate, s-1
inline constexpr double kEarthRadius = 6.371e6;        // m
inline constexpr double kRhoIce = 917.0;               // kg m-3
inline constexpr double kRhoSnow = 330.0;              // kg m-3
inline constexpr double kRhoWater = 1026.0;            // sea water, kg m-3
inline constexpr double kRhoAir = 1.3;                 // kg m-3
inline constexpr double kLatentFusion = 3.34e5;        // J kg-1
inline constexpr double kLatentSublimation = 2.835e6;  // J kg-1
inline constexpr double kLatentVaporisation = 2.501e6; // J kg-1
inline constexpr double kCondIce = 2.0;                // W m-1 K-1
inline constexpr double kCondSnow = 0.30;              // W m-1 K-1
inline constexpr double kEmissivity = 0.985;           // ice/snow longwave emissivity
inline constexpr double kStefanBoltzmann = 5.67e-8;    // W m-2 K-4
inline constexpr double kCpWater = 4218.0;             // J kg-1 K-1
inline constexpr double kCpAir = 1005.0;               // J kg-1 K-1
inline constexpr double kT0 = 273.15;                  // 0 degC in K
inline constexpr double kFreezingSalinityCoeff = 0.054;  // T_f = -0.054 S (degC, S in psu)

}  // namespace floes::constants
