#pragma once
// The text of the outputs derived from the motions: point responses and the forces by category.
#include <string>
#include <vector>

#include "postprocessing/ForceBalance.hpp"
#include "postprocessing/NaturalFrequencies.hpp"
#include "postprocessing/Points.hpp"
#include "postprocessing/Power.hpp"
#include "postprocessing/Statistics.hpp"
#include "waves/SeaState.hpp"
#include "writers/ResponseWriter.hpp"

namespace ofreq {

// <timeName>/point<Quantity> (pointMotion, pointVelocity, ...): class pointResponse, one sub-dictionary per point
// with its body, position, components (x y z) and one row of (re im) per direction.
// `values` [point][frequency]: each point's response, 3 x nDirections (pointValues).
std::string pointResponseFileName(Quantity q);
std::string pointResponseFile(const CaseModel& model, const std::vector<BodyPoint>& points,
                              const std::vector<std::vector<MatrixXc>>& values, std::size_t frequency, Quantity q,
                              const std::string& timeName);
// postProcessing/points/<quantity>/<point>.dat; `values` [frequency] of the point.
std::string pointTable(const CaseModel& model, const BodyPoint& point, const std::vector<MatrixXc>& values, Quantity q);
// The point's response of quantity q at frequency f (3 x nDirections): q.factor(omega) pointResponse.
MatrixXc pointValues(const CaseModel& model, const RunResults& results, const BodyPoint& point, std::size_t frequency,
                     Quantity q);

// <timeName>/forces: class bodyForces, per body every category of the force balance; `forces` [body] at the
// frequency.
std::string forcesFile(const CaseModel& model, const std::vector<BodyForces>& forces, std::size_t frequency,
                       const std::string& timeName);
// postProcessing/forces/<body>.dat: one line per frequency, direction, category and DOF; `forces` [frequency][body].
std::string forcesTable(const CaseModel& model, const std::vector<std::vector<BodyForces>>& forces, std::size_t body);

// Every category of a body's forces, in file order, with its name.
template <class Visit>
void eachCategory(const BodyForces& f, Visit visit) {
    visit("userActive", "", f.userActive);
    for (const NamedForce& r : f.userReactive) visit("userReactive", r.name, r.value);
    for (const NamedForce& c : f.crossBody) visit("crossBody", c.name + "/" + c.linkedBody, c.value);
    visit("excitation", "", f.excitation);
    visit("radiation", "", f.radiation);
    visit("hydrostatic", "", f.hydrostatic);
    visit("inertial", "", f.inertial);
    visit("sum", "", f.sum);
}

// <timeName>/power: class absorbedPower, per absorber the power (W/m^2) and capture width (m) per direction;
// `absorbed` [absorber] at the frequency, per direction (absorbedPower).
std::string powerFile(const CaseModel& model, const PowerSettings& power, const std::vector<VectorX>& absorbed,
                      std::size_t frequency, const std::string& timeName);
// postProcessing/power/<absorber>.dat: omega direction power captureWidth; `absorbed` [frequency][absorber].
std::string powerTable(const CaseModel& model, const PowerSettings& power,
                       const std::vector<std::vector<VectorX>>& absorbed, std::size_t absorber);

// A sea state of the run, with its weights over the case's directions and the share of the spectrum's m0 that
// the case's frequencies cover (the trapezoidal m0 of S over them, divided by Hs^2 / 16).
struct SeaStateRun {
    waves::SeaState state;
    std::vector<double> weights;
    double coverage = 0;
};

// What the statistics output computes for one sea state (functionObjects/StatisticsFunction.cpp).
struct SeaStateResults {
    std::vector<std::vector<std::vector<ResponseStatistics>>> bodies;  // [quantity][body][dof]
    std::vector<std::vector<std::vector<ResponseStatistics>>> points;  // [quantity][point][component x y z]
    std::vector<MatrixX> spectra;  // [body]: S_<dof> = sum_k w_k |X|^2 S_wave, nFrequencies x nDofs
    double energyFlux = 0;         // with power: J = rho g^2 int S / (2 omega) d omega, W/m
    std::vector<double> power;     // with power, [absorber]: P = int 2 S(omega) sum_k w_k P(omega, beta_k), W
};

// postProcessing/statistics/<seaState>/<quantity> (class responseStatistics) of controlDict's outputs[quantity]: per
// body, one number per DOF of m0 m1 m2 m4 rms significantAmplitude significantDoubleAmplitude Tz
// mostProbableMaximum.
std::string statisticsFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r,
                           std::size_t quantity);
// postProcessing/statistics/<seaState>/point<Quantity>: the same per point, components x y z.
std::string pointStatisticsFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r,
                                const std::vector<BodyPoint>& points, std::size_t quantity);
// postProcessing/statistics/<seaState>/<body>.dat: one line per quantity and DOF.
std::string statisticsTable(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r, std::size_t body);
// postProcessing/spectra/<seaState>/<body>.dat: omega, S_wave and the motion spectrum of every DOF.
std::string spectraTable(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r, std::size_t body);
// postProcessing/statistics/<seaState>/power: the mean absorbed power P, the energy flux J (deep water) and the
// capture width P / J.
std::string seaStatePowerFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r,
                              const PowerSettings& power);

// postProcessing/naturalFrequencies: class naturalFrequencies, one sub-dictionary per mode.
std::string naturalFrequenciesFile(const CaseModel& model, const RunResults& results, const NaturalFrequencies& nf);

}  // namespace ofreq
