#pragma once
// Bretschneider and ITTC (`spectrum Bretschneider;`, `spectrum ITTC;`): the Pierson-Moskowitz shape from Hs and one
// of three periods, converted to Tp with the exact Pierson-Moskowitz relations.
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "waves/Spectrum.hpp"

namespace ofreq::waves {

// Which period the spectrum is given by: peak Tp = 2 pi / omega_p, mean zero-upcrossing Tz = 2 pi sqrt(m0 / m2),
// mean T1 = 2 pi m0 / m1.
enum class Period { Tp, Tz, T1 };

// The Pierson-Moskowitz relations between its periods, from its moments
// m_n = Hs^2 / 16 omega_p^n (5/4)^(n/4) Gamma(1 - n/4):
// Tp = Tz (5 pi / 4)^(1/4) = 1.40772 Tz and Tp = T1 (5/4)^(1/4) Gamma(3/4) = 1.29572 T1.
double peakPeriodFromTz(double tz);
double peakPeriodFromT1(double t1);

// Hs in m, the period in s.
Spectrum bretschneider(double hs, Period given, double period);
Spectrum ittc(double hs, Period given, double period);

// Hs and exactly one of Tp, Tz, T1.
Spectrum readBretschneider(const dict::Dictionary& d, Log& log);
Spectrum readIttc(const dict::Dictionary& d, Log& log);

}  // namespace ofreq::waves
