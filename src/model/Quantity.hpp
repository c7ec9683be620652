#pragma once
// A response quantity of the outputs list: the v-th time derivative of the motion, (i omega)^v X (docs/output.md).
// Its name, meaning, units and factor live here only; every writer reads them from here.
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofreq {

// (i omega)^v, the factor of the v-th time derivative under exp(+i omega t): v multiplications by i omega, the one
// place it is computed, so that every response and force written with it agrees to the last bit.
std::complex<double> derivativeFactor(int v, double omega);

class Quantity {
public:
    static const Quantity motion, velocity, acceleration;

    // The quantity an `outputs` word names: motion (v = 0), velocity (1), acceleration (2), derivative<N> (N = 3 to
    // 99, no leading zero); nothing for any other word (the caller says what else it accepts).
    static std::optional<Quantity> parse(std::string_view word);

    int order() const { return order_; }  // v
    std::string name() const;             // the outputs word: motion, velocity, acceleration, derivative<N>
    std::string meaning() const;          // X, i omega X, -omega^2 X, (i omega)^N X
    // Per unit wave amplitude: m/m, (m/s)/m, (m/s^N)/m for a translation; rad/m, (rad/s)/m, ... for a rotation.
    std::string translationUnit() const { return unit("m"); }
    std::string rotationUnit() const { return unit("rad"); }
    std::string translationUnits() const { return "translations in " + translationUnit(); }
    std::string units() const { return translationUnits() + ", rotations in " + rotationUnit(); }
    std::complex<double> factor(double omega) const { return derivativeFactor(order_, omega); }  // (i omega)^v

    bool operator==(const Quantity& o) const { return order_ == o.order_; }
    bool operator!=(const Quantity& o) const { return order_ != o.order_; }

private:
    constexpr explicit Quantity(int order) : order_(order) {}
    std::string unit(const char* base) const;
    int order_;
};
inline constexpr const Quantity Quantity::motion{0};
inline constexpr const Quantity Quantity::velocity{1};
inline constexpr const Quantity Quantity::acceleration{2};

// (motion velocity ...): a list of quantities as dict::lookupOrDefault notes it when it is the default taken.
std::string defaultText(const std::vector<Quantity>& quantities);

}  // namespace ofreq
