#include "writers/PostWriters.hpp"

#include <algorithm>
#include <cmath>

#include "core/FoamHeader.hpp"
#include "core/NumberFormat.hpp"

namespace ofreq {

namespace {

// The start of every per-frequency output file: its FoamFile header, the comment lines that say what it holds,
// and the frequency and directions it is at.
std::string frequencyFileStart(const CaseModel& model, std::size_t f, const char* cls, const std::string& timeName,
                               const std::string& object, const std::string& comment) {
    std::string s = foamFileHeader(cls, timeName, object) + comment;
    appendFrequencyAndDirections(s, model, model.control.frequencies[f]);
    return s;
}

void dofsLine(std::string& s, const Body& body) {
    s += "    dofs    (";
    for (std::size_t i = 0; i < body.dofs.size(); ++i) {
        if (i) s += ' ';
        s += dofName(body.dofs[i]);
    }
    s += ");\n";
}

}  // namespace

MatrixXc pointValues(const CaseModel& model, const RunResults& results, const BodyPoint& p, std::size_t f, Quantity q) {
    const Body& body = model.bodies[p.body];
    const MatrixXc& x = results.motion[f];
    return q.factor(model.control.frequencies[f]) *
           pointResponse(p, body,
                         x.middleRows(results.layout.offset[p.body], static_cast<Eigen::Index>(body.dofs.size())));
}

std::string pointResponseFileName(Quantity q) {
    std::string n = q.name();
    n[0] = static_cast<char>(n[0] - 'a' + 'A');
    return "point" + n;
}

std::string pointResponseFile(const CaseModel& model, const std::vector<BodyPoint>& points,
                              const std::vector<std::vector<MatrixXc>>& values, std::size_t f, Quantity q,
                              const std::string& timeName) {
    const int p = model.control.writePrecision;
    std::string s =
        frequencyFileStart(model, f, "pointResponse", timeName, pointResponseFileName(q),
                           "// oFreq " + q.name() +
                               " of points, x_p = xi + theta x (p - referencePoint), per unit wave amplitude,\n"
                               "// time dependence exp(+i omega t); translations of the point along global x y z: " +
                               q.translationUnits() + ".\n");
    for (std::size_t i = 0; i < points.size(); ++i) {
        const BodyPoint& bp = points[i];
        s += "\n" + bp.name + "\n{\n    body    " + model.bodies[bp.body].name + ";\n    position (";
        for (int k = 0; k < 3; ++k) {
            if (k) s += ' ';
            appendNumber(s, bp.position(k), 17);
        }
        s += ");\n    dofs    (x y z);\n    value\n";
        appendValueRows(s, values[i][f], p, "    ");
        s += ";\n}\n";
    }
    return s;
}

std::string pointTable(const CaseModel& model, const BodyPoint& bp, const std::vector<MatrixXc>& values, Quantity q) {
    const int p = model.control.writePrecision;
    std::string s = "# oFreq " + q.name() + " of point " + bp.name + " on body " + model.bodies[bp.body].name +
                    ", per unit wave amplitude; time dependence exp(+i omega t)\n# " + q.translationUnits() +
                    " along global x y z; phase in degrees\n# omega[rad/s] direction[deg] component amplitude[" +
                    q.translationUnit() + "] phase[deg] real[" + q.translationUnit() + "] imag[" + q.translationUnit() +
                    "]\n";
    static const char* names[3] = {"x", "y", "z"};
    for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
        const MatrixXc& v = values[f];
        for (Eigen::Index j = 0; j < v.cols(); ++j)
            for (int k = 0; k < 3; ++k)
                appendTableRow(s, model.control.frequencies[f], model.control.directions[static_cast<std::size_t>(j)],
                               names[k], v(k, j), p);
    }
    return s;
}

std::string forcesFile(const CaseModel& model, const std::vector<BodyForces>& forces, std::size_t f,
                       const std::string& timeName) {
    const int p = model.control.writePrecision;
    std::string s = frequencyFileStart(
        model, f, "bodyForces", timeName, "forces",
        "// oFreq forces on each body by category, per unit wave amplitude, time dependence exp(+i omega t):\n"
        "// forces in N/m, moments in N m/m, about the body's referencePoint. Reactive terms exert\n"
        "// -sum_v (i omega)^v K_v X, the inertial (d'Alembert) force is omega^2 M X; `sum` is zero to round-off.\n");
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        const BodyForces& bf = forces[b];
        s += "\n" + model.bodies[b].name + "\n{\n";
        dofsLine(s, model.bodies[b]);
        std::string open;  // the sub-dictionary (userReactive, crossBody) being written
        eachCategory(bf, [&](const char* category, const std::string& name, const MatrixXc& v) {
            if (open != category && !open.empty()) {
                s += "    }\n";
                open.clear();
            }
            if (name.empty()) {
                s += "    " + std::string(category) + "\n";
                appendValueRows(s, v, p, "    ");
                s += ";\n";
                return;
            }
            if (open != category) {
                s += "    " + std::string(category) + "\n    {\n";
                open = category;
            }
            const std::size_t slash = name.find('/');
            if (slash == std::string::npos) {
                s += "        " + name + "\n";
                appendValueRows(s, v, p, "        ");
                s += ";\n";
            } else {  // crossBody: force { linkedBody (...); }
                s += "        " + name.substr(0, slash) + "\n        {\n            " + name.substr(slash + 1) + "\n";
                appendValueRows(s, v, p, "            ");
                s += ";\n        }\n";
            }
        });
        if (!open.empty()) s += "    }\n";
        s += "}\n";
    }
    return s;
}

std::string forcesTable(const CaseModel& model, const std::vector<std::vector<BodyForces>>& forces, std::size_t b) {
    const int p = model.control.writePrecision;
    const Body& body = model.bodies[b];
    std::string s =
        "# oFreq forces on body " + body.name +
        " by category, per unit wave amplitude; exp(+i omega t)\n"
        "# forces in N/m, moments in N m/m, about the referencePoint; label = category[/force[/linkedBody]]:dof\n"
        "# omega[rad/s] direction[deg] label amplitude[N/m|N*m/m] phase[deg] real[N/m|N*m/m] "
        "imag[N/m|N*m/m]\n";
    for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
        const double omega = model.control.frequencies[f];
        const BodyForces& bf = forces[f][b];
        for (std::size_t j = 0; j < model.control.directions.size(); ++j)
            eachCategory(bf, [&](const char* category, const std::string& name, const MatrixXc& v) {
                const std::string prefix = std::string(category) + (name.empty() ? "" : "/" + name) + ":";
                for (std::size_t i = 0; i < body.dofs.size(); ++i)
                    appendTableRow(s, omega, model.control.directions[j], prefix + std::string(dofName(body.dofs[i])),
                                   v(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), p);
            });
    }
    return s;
}

std::string powerFile(const CaseModel& model, const PowerSettings& power, const std::vector<VectorX>& absorbed,
                      std::size_t f, const std::string& timeName) {
    const int p = model.control.writePrecision;
    const double omega = model.control.frequencies[f];
    std::string s = frequencyFileStart(model, f, "absorbedPower", timeName, "power",
                                       "// oFreq mean absorbed power of each absorber of constant/power, P = -1/2 Re "
                                       "sum conj(V) . F over its forces,\n"
                                       "// in W per (m of wave amplitude)^2, one value per direction; captureWidth = P "
                                       "/ J (m), J = rho g^2 / (4 omega)\n"
                                       "// the deep-water energy flux of a unit-amplitude wave.\n");
    for (std::size_t k = 0; k < power.absorbers.size(); ++k) {
        const VectorX& pw = absorbed[k];
        s += "\n" + power.absorbers[k].name + "\n{\n    power           (";
        for (Eigen::Index j = 0; j < pw.size(); ++j) {
            if (j) s += ' ';
            appendNumber(s, pw(j), p);
        }
        s += ");\n    captureWidth    (";
        for (Eigen::Index j = 0; j < pw.size(); ++j) {
            if (j) s += ' ';
            appendNumber(s, omega > 0 ? pw(j) / energyFlux(power, omega) : 0.0, p);
        }
        s += ");\n}\n";
    }
    return s;
}

std::string powerTable(const CaseModel& model, const PowerSettings& power,
                       const std::vector<std::vector<VectorX>>& absorbed, std::size_t k) {
    const int p = model.control.writePrecision;
    const Absorber& a = power.absorbers[k];
    std::string s = "# oFreq mean absorbed power of " + a.name + " (forces";
    for (const std::string& f : a.forces) s += " " + f;
    s += "), per unit wave amplitude squared; capture width P / J with J = rho g^2 / (4 omega), rho = ";
    appendNumber(s, power.rho, 6);
    s += ", g = ";
    appendNumber(s, power.g, 6);
    s += "\n# omega[rad/s] direction[deg] power[W/m^2] captureWidth[m]\n";
    for (std::size_t f = 0; f < model.control.frequencies.size(); ++f) {
        const double omega = model.control.frequencies[f];
        const VectorX& pw = absorbed[f][k];
        for (Eigen::Index j = 0; j < pw.size(); ++j) {
            appendNumber(s, omega, 17);
            s += ' ';
            appendNumber(s, model.control.directions[static_cast<std::size_t>(j)], 17);
            s += ' ';
            appendNumber(s, pw(j), p);
            s += ' ';
            appendNumber(s, omega > 0 ? pw(j) / energyFlux(power, omega) : 0.0, p);
            s += '\n';
        }
    }
    return s;
}

namespace {

void seaStateHeader(std::string& s, const SeaStateRun& run) {
    s += "// sea state " + run.state.name + ": " + run.state.spectrum.describe() + "; heading ";
    appendNumber(s, run.state.heading, 10);
    s += " deg, spreading s = ";
    appendNumber(s, run.state.spreading, 10);
    s += ", duration ";
    appendNumber(s, run.state.duration, 10);
    s += " s\n// Spectral moments m_n = int omega^n S_x d omega by the trapezoidal rule over the case's frequencies, "
         "which\n"
         "// cover a fraction ";
    appendNumber(s, run.coverage, 6);
    s += " of the wave spectrum's m0. rms = sqrt(m0), significantAmplitude = 2 sqrt(m0), Tz = 2 pi sqrt(m0/m2),\n"
         "// mostProbableMaximum = sqrt(2 m0 ln(duration/Tz)) (0 without a duration).\n";
}

void statisticsEntries(std::string& s, const std::vector<ResponseStatistics>& st, int p) {
    auto row = [&](const char* key, auto get) {
        s += "    ";
        s += key;
        s += std::string(std::max<std::size_t>(1, 28 - std::string(key).size()), ' ') + "(";
        for (std::size_t i = 0; i < st.size(); ++i) {
            if (i) s += ' ';
            appendNumber(s, get(st[i]), p);
        }
        s += ");\n";
    };
    row("m0", [](const ResponseStatistics& r) { return r.m.m0; });
    row("m1", [](const ResponseStatistics& r) { return r.m.m1; });
    row("m2", [](const ResponseStatistics& r) { return r.m.m2; });
    row("m4", [](const ResponseStatistics& r) { return r.m.m4; });
    row("rms", [](const ResponseStatistics& r) { return r.rms; });
    row("significantAmplitude", [](const ResponseStatistics& r) { return r.significantAmplitude; });
    row("significantDoubleAmplitude", [](const ResponseStatistics& r) { return r.significantDoubleAmplitude; });
    row("Tz", [](const ResponseStatistics& r) { return r.tz; });
    row("mostProbableMaximum", [](const ResponseStatistics& r) { return r.mostProbableMaximum; });
}

}  // namespace

std::string statisticsFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r, std::size_t k) {
    const Quantity q = model.control.outputs[k];
    std::string s = foamFileHeader("responseStatistics", "postProcessing/statistics/" + run.state.name, q.name());
    s += "// oFreq statistics of " + q.name() + " (" + q.meaning() +
         ") in the sea state: rms and amplitudes in\n"
         "// the response's own units (the RAO's " +
         q.units() +
         ", times metres of wave), m_n in their squares\n"
         "// times (rad/s)^n.\n";
    seaStateHeader(s, run);
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
        s += "\n" + model.bodies[b].name + "\n{\n";
        dofsLine(s, model.bodies[b]);
        statisticsEntries(s, r.bodies[k][b], model.control.writePrecision);
        s += "}\n";
    }
    return s;
}

std::string pointStatisticsFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r,
                                const std::vector<BodyPoint>& points, std::size_t k) {
    const Quantity q = model.control.outputs[k];
    std::string s =
        foamFileHeader("responseStatistics", "postProcessing/statistics/" + run.state.name, pointResponseFileName(q));
    s += "// oFreq statistics of the points' " + q.name() + " along global x y z\n";
    seaStateHeader(s, run);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const BodyPoint& p = points[i];
        s += "\n" + p.name + "\n{\n    body    " + model.bodies[p.body].name + ";\n    dofs    (x y z);\n";
        statisticsEntries(s, r.points[k][i], model.control.writePrecision);
        s += "}\n";
    }
    return s;
}

std::string statisticsTable(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r, std::size_t b) {
    const int p = model.control.writePrecision;
    std::string s =
        "# oFreq statistics of body " + model.bodies[b].name + " in sea state " + run.state.name + ": " +
        run.state.spectrum.describe() +
        "\n# u = the unit of the response, by quantity and DOF: m or rad (motion), m/s or rad/s (velocity), "
        "m/s^2 or rad/s^2 (acceleration), m/s^N or rad/s^N (derivativeN)\n# quantity dof m0[u^2] "
        "m1[u^2*rad/s] m2[u^2*(rad/s)^2] m4[u^2*(rad/s)^4] rms[u] significantAmplitude[u] "
        "significantDoubleAmplitude[u] Tz[s] mostProbableMaximum[u]\n";
    for (std::size_t k = 0; k < model.control.outputs.size(); ++k) {
        const Quantity q = model.control.outputs[k];
        const std::vector<ResponseStatistics>& st = r.bodies[k][b];
        for (std::size_t i = 0; i < st.size(); ++i) {
            s += q.name() + " " + std::string(dofName(model.bodies[b].dofs[i]));
            for (double v : {st[i].m.m0, st[i].m.m1, st[i].m.m2, st[i].m.m4, st[i].rms, st[i].significantAmplitude,
                             st[i].significantDoubleAmplitude, st[i].tz, st[i].mostProbableMaximum}) {
                s += ' ';
                appendNumber(s, v, p);
            }
            s += '\n';
        }
    }
    return s;
}

std::string spectraTable(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r, std::size_t b) {
    const int p = model.control.writePrecision;
    const Body& body = model.bodies[b];
    std::string s = "# oFreq motion spectra of body " + body.name + " in sea state " + run.state.name + ": " +
                    run.state.spectrum.describe() +
                    "\n# S_wave in m^2 s/rad; S_<dof> = sum_k w_k |X|^2 S_wave, in m^2 s/rad "
                    "(translations) or rad^2 s/rad (rotations)\n# omega[rad/s] S_wave[m^2/(rad/s)]";
    for (Dof d : body.dofs)
        s += " S_" + std::string(dofName(d)) + (isRotation(d) ? "[rad^2/(rad/s)]" : "[m^2/(rad/s)]");
    s += '\n';
    std::vector<std::size_t> order(model.control.frequencies.size());
    for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) {
        return model.control.frequencies[a] < model.control.frequencies[c];
    });
    for (std::size_t f : order) {
        const double omega = model.control.frequencies[f];
        const double sw = run.state.spectrum(omega);
        appendNumber(s, omega, 17);
        s += ' ';
        appendNumber(s, sw, p);
        for (std::size_t i = 0; i < body.dofs.size(); ++i) {
            s += ' ';
            appendNumber(s, r.spectra[b](static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(i)), p);
        }
        s += '\n';
    }
    return s;
}

std::string seaStatePowerFile(const CaseModel& model, const SeaStateRun& run, const SeaStateResults& r,
                              const PowerSettings& power) {
    const int p = model.control.writePrecision;
    std::string s = foamFileHeader("seaStatePower", "postProcessing/statistics/" + run.state.name, "power");
    s += "// oFreq mean absorbed power in the sea state: P = int 2 S(omega) sum_k w_k P1(omega, beta_k) d omega, P1 "
         "the\n"
         "// power per unit amplitude squared; J = rho g^2 int S(omega) / (2 omega) d omega, the deep-water energy "
         "flux\n"
         "// per metre of crest; captureWidth = P / J. Trapezoidal rule over the case's frequencies.\n";
    seaStateHeader(s, run);
    const double j = r.energyFlux;
    s += "\nenergyFlux      ";
    appendNumber(s, j, p);
    s += ";   // W/m\n";
    for (std::size_t k = 0; k < power.absorbers.size(); ++k) {
        const double pm = r.power[k];
        s += "\n" + power.absorbers[k].name + "\n{\n    power           ";
        appendNumber(s, pm, p);
        s += ";   // W\n    captureWidth    ";
        appendNumber(s, j > 0 ? pm / j : 0.0, p);
        s += ";   // m\n}\n";
    }
    return s;
}

std::string naturalFrequenciesFile(const CaseModel& model, const RunResults& results, const NaturalFrequencies& nf) {
    const int p = model.control.writePrecision;
    std::string s = foamFileHeader("naturalFrequencies", "postProcessing", "naturalFrequencies");
    s += "// Natural frequencies of the coupled undamped system, the roots of det(K0 - omega^2 (M + A(omega))) = 0\n"
         "// with the frequency-dependent added mass (docs/output.md); dampingRatio = v' B v / (2 omega v' (M + A) v)\n"
         "// with the damping at that frequency; dominantDof carries the largest share of the modal potential\n"
         "// energy v_i (K0 v)_i / v' K0 v; shape normalised so that its largest entry is 1.\n\n";
    s += "freeModes   " + std::to_string(nf.freeModes) + ";   // modes without restoring (zero natural frequency)\n";
    for (std::size_t k = 0; k < nf.modes.size(); ++k) {
        const NaturalMode& m = nf.modes[k];
        s += "\nmode" + std::to_string(k + 1) + "\n{\n    frequency       ";
        appendNumber(s, m.frequency, p);
        s += ";   // rad/s\n    period          ";
        appendNumber(s, m.frequency > 0 ? 2 * std::acos(-1.0) / m.frequency : 0.0, p);
        s += ";   // s\n    dampingRatio    ";
        appendNumber(s, m.dampingRatio, p);
        s += ";\n    dominantDof     " + m.dominantDof + ";\n    energyShare     ";
        appendNumber(s, m.energyShare, p);
        s += ";\n    converged       " + std::string(m.converged ? "true" : "false") + ";\n    iterations      " +
             std::to_string(m.iterations) + ";\n";
        if (!m.note.empty()) s += "    note            \"" + m.note + "\";\n";
        s += "    shape\n    {\n";
        for (std::size_t b = 0; b < model.bodies.size(); ++b) {
            const Body& body = model.bodies[b];
            s += "        " + body.name + " { dofs (";
            for (std::size_t i = 0; i < body.dofs.size(); ++i) s += (i ? " " : "") + std::string(dofName(body.dofs[i]));
            s += "); value (";
            for (std::size_t i = 0; i < body.dofs.size(); ++i) {
                if (i) s += ' ';
                appendNumber(s, m.shape(results.layout.offset[b] + static_cast<Eigen::Index>(i)), p);
            }
            s += "); }\n";
        }
        s += "    }\n}\n";
    }
    return s;
}

}  // namespace ofreq
