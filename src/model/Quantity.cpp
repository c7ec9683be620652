#include "model/Quantity.hpp"

namespace ofreq {

namespace {

// The orders with names of their own: the outputs word and the meaning of each.
struct Named {
    const char* name;
    const char* meaning;
};
constexpr Named named[] = {{"motion", "X"}, {"velocity", "i omega X"}, {"acceleration", "-omega^2 X"}};

}  // namespace

std::optional<Quantity> Quantity::parse(std::string_view w) {
    for (int v = 0; v < 3; ++v)
        if (w == named[v].name) return Quantity(v);
    constexpr std::string_view prefix = "derivative";
    if (w.size() <= prefix.size() || w.size() > prefix.size() + 2 || w.substr(0, prefix.size()) != prefix ||
        w[prefix.size()] == '0')
        return std::nullopt;
    int order = 0;
    for (char c : w.substr(prefix.size())) {
        if (c < '0' || c > '9') return std::nullopt;
        order = order * 10 + (c - '0');
    }
    if (order < 3) return std::nullopt;  // derivative1, derivative2 are spelled velocity, acceleration
    return Quantity(order);
}

std::string Quantity::name() const {
    return order_ < 3 ? named[order_].name : "derivative" + std::to_string(order_);
}

std::string Quantity::meaning() const {
    return order_ < 3 ? named[order_].meaning : "(i omega)^" + std::to_string(order_) + " X";
}

std::string Quantity::unit(const char* base) const {
    const std::string u = base;
    switch (order_) {
        case 0:
            return u + "/m";
        case 1:
            return "(" + u + "/s)/m";
        default:
            return "(" + u + "/s^" + std::to_string(order_) + ")/m";
    }
}

std::string defaultText(const std::vector<Quantity>& quantities) {
    std::string s = "(";
    for (const Quantity& q : quantities) s += (s.size() > 1 ? " " : "") + q.name();
    return s + ")";
}

std::complex<double> derivativeFactor(int v, double omega) {
    std::complex<double> f(1.0, 0.0);
    for (int k = 0; k < v; ++k) f *= std::complex<double>(0.0, omega);
    return f;
}

}  // namespace ofreq
