#pragma once
// One-sided wave elevation spectra S(omega), omega in rad/s, S in m^2 s/rad (docs/waves.md). Each spectrum type is
// one class behind SpectrumModel, in its own file of spectra/ (JONSWAP, Pierson-Moskowitz, Bretschneider and ITTC,
// custom tables), and one line of the table in SeaState.cpp that maps the `spectrum` keyword to its reader. Every
// spectrum satisfies 4 sqrt(m0) = Hs, m0 = int_0^inf S(omega) d omega.
#include <memory>
#include <string>

namespace ofreq::waves {

// One spectrum type: what it is called, its density and its parameters for the log.
class SpectrumModel {
public:
    virtual ~SpectrumModel() = default;
    virtual double density(double omega) const = 0;  // m^2 s/rad, at omega > 0
    // The factor C of S = C S_PM gamma^r (JONSWAP); 1 for the Pierson-Moskowitz shapes and custom tables.
    virtual double normalisation() const { return 1; }

    const std::string type;         // the `spectrum` keyword: JONSWAP, PiersonMoskowitz, ...
    const double hs;                // m: the Hs it was built for
    const double omegaP;            // rad/s: the peak frequency
    const std::string description;  // one line for the log: type and parameters

protected:
    SpectrumModel(std::string type, double hs, double omegaP, std::string description)
        : type(std::move(type)), hs(hs), omegaP(omegaP), description(std::move(description)) {}
};

// A spectrum of any type, as a value: sea states hold it, statistics and writers evaluate it. The factories of
// spectra/ check their arguments (std::invalid_argument); the dictionary readers check them first, with the file
// and line.
class Spectrum {
public:
    explicit Spectrum(std::shared_ptr<const SpectrumModel> model) : model_(std::move(model)) {}

    double operator()(double omega) const { return omega > 0 ? model_->density(omega) : 0; }  // 0 at omega <= 0
    double significantWaveHeight() const { return model_->hs; }  // m: the Hs it was built for
    double peakFrequency() const { return model_->omegaP; }      // rad/s
    double peakPeriod() const;                                   // s, 2 pi / peakFrequency
    const std::string& type() const { return model_->type; }
    double normalisation() const { return model_->normalisation(); }
    std::string describe() const { return model_->description; }

private:
    std::shared_ptr<const SpectrumModel> model_;
};

namespace detail {
constexpr double pi = 3.14159265358979323846;
std::string num(double v);                // %.6g, the precision of describe()
void require(bool ok, const char* what);  // std::invalid_argument "waves::Spectrum: what" unless ok
bool positive(double v);                  // finite and > 0
}  // namespace detail

}  // namespace ofreq::waves
