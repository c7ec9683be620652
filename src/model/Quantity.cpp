#include "model/Quantity.hpp"

namespace ofreq {

std::optional<Quantity> Quantity::parse(std::string_view w) {
    if (w == "motion") return motion;
    if (w == "velocity") return velocity;
    if (w == "acceleration") return acceleration;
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
    switch (order_) {
        case 0:
            return "motion";
        case 1:
            return "velocity";
        case 2:
            return "acceleration";
        default:
            return "derivative" + std::to_string(order_);
    }
}

std::string Quantity::meaning() const {
    switch (order_) {
        case 0:
            return "X";
        case 1:
            return "i omega X";
        case 2:
            return "-omega^2 X";
        default:
            return "(i omega)^" + std::to_string(order_) + " X";
    }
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
