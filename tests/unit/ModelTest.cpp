// Unit tests of the case model: readCase on small case directories written by each test into a temporary
// directory (system/controlDict, constant/bodies, constant/forces, constant/hydroData/*).
#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.hpp"
#include "assembly/MomentumMatrix.hpp"
#include "hydro/Symmetry.hpp"
#include "model/CaseModel.hpp"
#include "model/Quantity.hpp"

using namespace ofreq;
using testsupport::TempDir;
using testsupport::thrown;

namespace {

std::string header(const std::string& cls, const std::string& location, const std::string& object) {
    return "FoamFile { version 2.0; format ascii; class " + cls + "; location \"" + location + "\"; object " + object +
           "; }\n";
}

// A case directory under construction.
class CaseDir {
public:
    CaseDir& control(const std::string& body) {
        return write("system/controlDict", header("dictionary", "system", "controlDict") + body);
    }
    CaseDir& bodies(const std::string& body) {
        return write("constant/bodies", header("dictionary", "constant", "bodies") + body);
    }
    CaseDir& forces(const std::string& body) {
        return write("constant/forces", header("dictionary", "constant", "forces") + body);
    }
    CaseDir& hydro(const std::string& name, const std::string& body) {
        return write("constant/hydroData/" + name, header("hydroData", "constant/hydroData", name) + body);
    }
    CaseDir& write(const std::string& relative, const std::string& text) {
        testsupport::writeFile(dir_ / relative, text);
        return *this;
    }
    CaseModel read() const { return readCase(dir_.path()); }
    InputError error() const {
        return thrown<InputError>([&] { readCase(dir_.path()); });
    }

private:
    TempDir dir_;
};

// A hydrodynamic database body (docs/hydro-data.md) with the given DOFs and grids, written as literal text so
// that values like 89.99999999999999 reach the parser exactly. Matrices: stiffness 100 (i + 1) on the diagonal,
// added mass (k + 1) on the diagonal at frequency k, zero damping, excitation (1 0) everywhere.
std::string hydroBody(const std::vector<std::string>& dofs, const std::string& referencePoint,
                      const std::vector<std::string>& frequencies, const std::vector<std::string>& directions,
                      const std::string& crossBody = "") {
    const std::size_t n = dofs.size();
    auto list = [](const std::vector<std::string>& v) {
        std::string s = "(";
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + v[i];
        return s + ")";
    };
    auto matrix = [n](double diagonal) {
        std::string s = "(";
        for (std::size_t i = 0; i < n; ++i) {
            s += " (";
            for (std::size_t j = 0; j < n; ++j) s += (j ? " " : "") + std::to_string(i == j ? diagonal : 0.0);
            s += ")";
        }
        return s + " )";
    };
    std::string s = "dofs " + list(dofs) + ";\nreferencePoint " + referencePoint + ";\nfrequencies " +
                    list(frequencies) + ";\ndirections " + list(directions) + ";\n";
    s += "hydrostaticStiffness (";
    for (std::size_t i = 0; i < n; ++i) {
        s += " (";
        for (std::size_t j = 0; j < n; ++j) s += (j ? " " : "") + std::to_string(i == j ? 100.0 * (i + 1) : 0.0);
        s += ")";
    }
    s += " );\naddedMass (";
    for (std::size_t k = 0; k < frequencies.size(); ++k) s += " " + matrix(k + 1.0);
    s += " );\ndamping (";
    for (std::size_t k = 0; k < frequencies.size(); ++k) s += " " + matrix(0.0);
    s += " );\nexcitation (";
    for (std::size_t j = 0; j < directions.size(); ++j) {
        s += " (";
        for (std::size_t k = 0; k < frequencies.size(); ++k) {
            s += " (";
            for (std::size_t i = 0; i < n; ++i) s += " (1 0)";
            s += " )";
        }
        s += " )";
    }
    s += " );\n" + crossBody;
    return s;
}

const std::vector<std::string> allSix{"surge", "sway", "heave", "roll", "pitch", "yaw"};

bool noteContains(const CaseModel& m, const std::string& text) {
    for (const std::string& n : m.notes)
        if (n.find(text) != std::string::npos) return true;
    return false;
}

const OrderMatrix* findOrder(const std::vector<OrderMatrix>& orders, int order) {
    for (const OrderMatrix& o : orders)
        if (o.order == order) return &o;
    return nullptr;
}

const std::string oneBody = "float { mass 5; inertia (2 0.1 0.2 3 0.3 4); centreOfMass (1 2 3); }\n";

}  // namespace

// ------------------------------------------------------------------------------------------------ controlDict

TEST(ModelControl, DefaultsAreTakenAndLogged) {
    CaseDir c;
    c.control("frequencies (0.5);\n").bodies(oneBody);
    const CaseModel m = c.read();
    EXPECT_EQ(m.control.frequencies, (std::vector<double>{0.5}));
    EXPECT_EQ(m.control.directions, (std::vector<double>{0.0}));
    ASSERT_EQ(m.control.outputs.size(), 1u);
    EXPECT_EQ(m.control.outputs[0], Quantity::motion);
    EXPECT_EQ(m.control.writePrecision, 10);
    EXPECT_TRUE(noteContains(m, "controlDict: directions not given, using the default (0)"));
    EXPECT_TRUE(noteContains(m, "controlDict: outputs not given, using the default (motion)"));
    EXPECT_TRUE(noteContains(m, "controlDict: writePrecision not given, using the default 10"));
    EXPECT_TRUE(m.warnings.empty());
}

TEST(ModelControl, ExplicitValuesKeepTheirOrder) {
    CaseDir c;
    c.control(
         "application oFreq;\nfrequencies (0.6 0.2 0.4);\ndirections (0 45 -90);\n"
         "outputs (velocity motion acceleration);\nwritePrecision 6;\n")
        .bodies(oneBody);
    const CaseModel m = c.read();
    EXPECT_EQ(m.control.frequencies, (std::vector<double>{0.6, 0.2, 0.4}));
    EXPECT_EQ(m.control.directions, (std::vector<double>{0, 45, -90}));
    EXPECT_EQ(m.control.outputs, (std::vector<Quantity>{Quantity::velocity, Quantity::motion, Quantity::acceleration}));
    EXPECT_EQ(m.control.writePrecision, 6);
    EXPECT_FALSE(noteContains(m, "not given, using the default"));
}

TEST(ModelControl, FrequencyRangeIsUniformInclusiveWithAnExactEnd) {
    CaseDir c;
    c.control("frequencies { start 0.1; end 0.7; number 7; }\n").bodies(oneBody);
    const std::vector<double> f = c.read().control.frequencies;
    // 0.1, 0.2, ..., 0.7: step (0.7 - 0.1) / 6 = 0.1.
    ASSERT_EQ(f.size(), 7u);
    EXPECT_EQ(f.front(), 0.1);
    EXPECT_EQ(f.back(), 0.7);  // exactly the end written, not 0.1 + 6 * 0.1 = 0.7000000000000001
    for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], 0.1 * static_cast<double>(i + 1), 1e-15) << i;

    CaseDir c2;
    c2.control("frequencies { start 0.3; end 3.0; number 10; }\n").bodies(oneBody);
    const std::vector<double> g = c2.read().control.frequencies;
    ASSERT_EQ(g.size(), 10u);
    EXPECT_EQ(g.back(), 3.0);
    EXPECT_NEAR(g[1], 0.6, 1e-15);

    CaseDir one;
    one.control("frequencies { start 0.8; end 0.8; number 1; }\n").bodies(oneBody);
    EXPECT_EQ(one.read().control.frequencies, (std::vector<double>{0.8}));
}

TEST(ModelControl, BadFrequencyRangesAreErrors) {
    struct Bad {
        const char* text;
        const char* message;
        const char* path;
    };
    for (const Bad& b : {
             Bad{"{ start 0.1; end 0.7; number 2.5; }", "expected a whole number of frequencies", "number"},
             Bad{"{ start 0.1; end 0.7; number 0; }", "expected a positive whole number of frequencies", "number"},
             Bad{"{ start 0.7; end 0.1; number 3; }", "found end <= start", "end"},
             Bad{"{ start 0.1; end 0.7; number 1; }", "found number 1 with end != start", "number"},
             Bad{"{ start -0.1; end 0.7; number 3; }", "expected a non-negative frequency", "start"},
             Bad{"{ start 0.1; end 0.7; step 0.1; }", "found the unknown keyword step", "step"},
             Bad{"{ start 0.1; end 0.7; }", "keyword number is undefined in dictionary controlDict/frequencies", ""},
         }) {
        CaseDir c;
        c.control(std::string("frequencies ") + b.text + "\n").bodies(oneBody);
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "system/controlDict") << b.text;
        EXPECT_EQ(e.where().firstLine, 2) << b.text;
        if (*b.path) {
            EXPECT_EQ(e.where().path, std::string("controlDict/frequencies/") + b.path) << b.text;
        }
        EXPECT_CONTAINS(e.what(), b.message);
    }
}

TEST(ModelControl, BadFrequencyListsAreErrors) {
    struct Bad {
        const char* text;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"(0.2 -0.4)", "found -0.4, expected a frequency >= 0 rad/s"},
             Bad{"(0.2 0.4 0.2)", "found the frequency 0.2 twice"},
             Bad{"()", "found an empty list, expected at least one frequency"},
             Bad{"(0.2 nan)", "found nan, expected a frequency in rad/s (finite)"},
             Bad{"(0.2 1e400)", "out of the range of a double"},
         }) {
        CaseDir c;
        c.control(std::string("frequencies ") + b.text + ";\n").bodies(oneBody);
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "system/controlDict") << b.text;
        EXPECT_CONTAINS(e.where().path, "controlDict/frequencies");
        EXPECT_CONTAINS(e.what(), b.message);
    }
    CaseDir none;
    none.control("directions (0);\n").bodies(oneBody);
    EXPECT_CONTAINS(none.error().what(), "keyword frequencies is undefined in dictionary controlDict");
}

TEST(ModelControl, OtherControlErrors) {
    struct Bad {
        const char* text;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"directions (0 45 0);", "found the direction 0 twice"},
             Bad{"outputs (motion motion);", "found the output motion twice"},
             Bad{"writePrecision 0;", "expected a whole number of significant digits from 1 to 17"},
             Bad{"writePrecision 18;", "from 1 to 17"},
             Bad{"writePrecision 6.5;", "from 1 to 17"},
             Bad{"application simpleFoam;", "found application simpleFoam, expected oFreq"},
             Bad{"endTime 5;", "found the unknown keyword endTime"},
         }) {
        CaseDir c;
        c.control(std::string("frequencies (0.5);\n") + b.text + "\n").bodies(oneBody);
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "system/controlDict") << b.text;
        EXPECT_EQ(e.where().firstLine, 3) << b.text;
        EXPECT_CONTAINS(e.what(), b.message);
    }
}

// ------------------------------------------------------------------------------------------------ Quantity

// docs/output.md: a response quantity is the v-th time derivative of the motion, (i omega)^v X; motion v = 0,
// velocity 1, acceleration 2, derivative<N> v = N for N = 3 to 99.
TEST(ModelQuantity, ParseNamesEveryOrderAndRoundTrips) {
    EXPECT_EQ(Quantity::parse("motion"), Quantity::motion);
    EXPECT_EQ(Quantity::parse("velocity"), Quantity::velocity);
    EXPECT_EQ(Quantity::parse("acceleration"), Quantity::acceleration);
    EXPECT_EQ(Quantity::motion.order(), 0);
    EXPECT_EQ(Quantity::velocity.order(), 1);
    EXPECT_EQ(Quantity::acceleration.order(), 2);
    for (int n = 3; n <= 99; ++n) {
        const std::string w = "derivative" + std::to_string(n);
        const std::optional<Quantity> q = Quantity::parse(w);
        ASSERT_TRUE(q) << w;
        EXPECT_EQ(q->order(), n);
        EXPECT_EQ(q->name(), w);
    }
    for (Quantity q : {Quantity::motion, Quantity::velocity, Quantity::acceleration})
        EXPECT_EQ(Quantity::parse(q.name()), q);
    // A list as an outputs entry writes it, for the note of a default.
    EXPECT_EQ(defaultText({Quantity::velocity, *Quantity::parse("derivative3")}), "(velocity derivative3)");
    EXPECT_EQ(defaultText({Quantity::motion}), "(motion)");
}

TEST(ModelQuantity, ParseRefusesWhatIsNotAResponseQuantity) {
    for (const char* w : {"derivative", "derivative0", "derivative1", "derivative2", "derivative03", "derivative100",
                          "derivative3x", "derivativex3", "Derivative3", "points", "forces", "Motion", "motions", ""})
        EXPECT_FALSE(Quantity::parse(w)) << w;
}

TEST(ModelQuantity, MeaningAndUnitsAreTheDerivativeOfTheMotion) {
    EXPECT_EQ(Quantity::motion.meaning(), "X");
    EXPECT_EQ(Quantity::velocity.meaning(), "i omega X");
    EXPECT_EQ(Quantity::acceleration.meaning(), "-omega^2 X");
    EXPECT_EQ(Quantity::parse("derivative4")->meaning(), "(i omega)^4 X");
    // Per unit wave amplitude (m): m/m, (m/s)/m, (m/s^2)/m, ... and the same with rad for rotations.
    EXPECT_EQ(Quantity::motion.translationUnit(), "m/m");
    EXPECT_EQ(Quantity::motion.rotationUnit(), "rad/m");
    EXPECT_EQ(Quantity::velocity.translationUnit(), "(m/s)/m");
    EXPECT_EQ(Quantity::velocity.rotationUnit(), "(rad/s)/m");
    EXPECT_EQ(Quantity::acceleration.translationUnit(), "(m/s^2)/m");
    EXPECT_EQ(Quantity::parse("derivative12")->rotationUnit(), "(rad/s^12)/m");
    EXPECT_EQ(Quantity::velocity.translationUnits(), "translations in (m/s)/m");
    EXPECT_EQ(Quantity::acceleration.units(), "translations in (m/s^2)/m, rotations in (rad/s^2)/m");
}

TEST(ModelQuantity, FactorIsIOmegaToTheOrder) {
    // (i omega)^v at omega = 2: 1, 2i, -4, -8i, 16, ... (exact in binary).
    const double omega = 2;
    EXPECT_EQ(Quantity::motion.factor(omega), Complex(1, 0));
    EXPECT_EQ(Quantity::velocity.factor(omega), Complex(0, 2));
    EXPECT_EQ(Quantity::acceleration.factor(omega), Complex(-4, 0));
    EXPECT_EQ(Quantity::parse("derivative3")->factor(omega), Complex(0, -8));
    EXPECT_EQ(Quantity::parse("derivative4")->factor(omega), Complex(16, 0));
    EXPECT_EQ(Quantity::parse("derivative7")->factor(omega), Complex(0, -128));
    EXPECT_EQ(derivativeFactor(5, 0.5), Complex(0, 1.0 / 32));
    // At a general frequency, against std::pow: agreement to round-off of v multiplications.
    for (int v = 0; v <= 20; ++v) {
        const Complex expected = std::pow(Complex(0, 1.3), v);
        EXPECT_LE(std::abs(derivativeFactor(v, 1.3) - expected), 1e-14 * std::abs(expected)) << v;
    }
}

// ------------------------------------------------------------------------------------------------ bodies

TEST(ModelBodies, DefaultsAllSixDofsAndTheReferencePointAtTheCentreOfMass) {
    CaseDir c;
    c.control("frequencies (0.5);\n").bodies(oneBody);
    const CaseModel m = c.read();
    ASSERT_EQ(m.bodies.size(), 1u);
    const Body& b = m.bodies[0];
    EXPECT_EQ(b.name, "float");
    EXPECT_EQ(b.mass, 5);
    EXPECT_EQ(b.dofs, (std::vector<Dof>{Dof::surge, Dof::sway, Dof::heave, Dof::roll, Dof::pitch, Dof::yaw}));
    EXPECT_EQ(b.centreOfMass, Vector3(1, 2, 3));
    EXPECT_EQ(b.referencePoint, Vector3(1, 2, 3));
    // (Ixx Ixy Ixz Iyy Iyz Izz) = (2 0.1 0.2 3 0.3 4), a symmetric tensor.
    Matrix3 expected;
    expected << 2, 0.1, 0.2, 0.1, 3, 0.3, 0.2, 0.3, 4;
    EXPECT_EQ(b.inertia, expected);
    EXPECT_TRUE(noteContains(m, "bodies/float: dofs not given, using all six"));
    EXPECT_TRUE(noteContains(m, "bodies/float: referencePoint not given, using the centreOfMass"));
    EXPECT_EQ(m.maxOrder, 2);  // the mass
    EXPECT_TRUE(b.activeForces.empty() && b.reactiveForces.empty() && b.crossBodyForces.empty());
    EXPECT_EQ(b.hydro, -1);
}

TEST(ModelBodies, DofSubsetInTheOrderGivenAndSeveralBodiesInFileOrder) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "zeta { mass 1; centreOfMass (0 0 0); referencePoint (1 0 0); dofs (heave surge); }\n"
            "alpha { mass 2; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (yaw heave pitch); }\n");
    const CaseModel m = c.read();
    ASSERT_EQ(m.bodies.size(), 2u);
    EXPECT_EQ(m.bodies[0].name, "zeta");  // file order, not alphabetical
    EXPECT_EQ(m.bodies[0].dofs, (std::vector<Dof>{Dof::heave, Dof::surge}));
    EXPECT_EQ(m.bodies[0].referencePoint, Vector3(1, 0, 0));
    EXPECT_EQ(m.bodies[0].inertia, Matrix3::Zero());  // no rotation: inertia may be left out
    EXPECT_EQ(m.bodies[1].dofs, (std::vector<Dof>{Dof::yaw, Dof::heave, Dof::pitch}));
    EXPECT_EQ(m.findBody("alpha"), 1u);
    EXPECT_EQ(m.findBody("beta"), std::string::npos);
}

TEST(ModelBodies, BodyErrors) {
    struct Bad {
        const char* body;
        const char* message;
        const char* path;
    };
    for (const Bad& b : {
             Bad{"mass -1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0);", "found -1, expected a positive mass in kg",
                 "bodies/float/mass"},
             Bad{"mass nan; inertia (1 0 0 1 0 1); centreOfMass (0 0 0);", "found nan", "bodies/float/mass"},
             Bad{"mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge swa);",
                 "found the unknown DOF 'swa'", "bodies/float/dofs[1]"},
             Bad{"mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (heave heave);",
                 "found the DOF heave twice", "bodies/float/dofs[1]"},
             Bad{"mass 1; inertia (1 0 0 1 0); centreOfMass (0 0 0);", "found a list of 5 items, expected 6 numbers",
                 ""},
             Bad{"mass 1; inertia (1 0 0 -1 0 1); centreOfMass (0 0 0);", "expected a positive semi-definite tensor",
                 "bodies/float/inertia"},
             Bad{"mass 1; centreOfMass (0 0 0); dofs (heave roll);",
                 "keyword inertia is undefined in dictionary bodies/float", ""},
             Bad{"mass 1; inertia (1 0 0 1 0 1);", "keyword centreOfMass is undefined in dictionary bodies/float", ""},
             Bad{"mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); colour red;", "found the unknown keyword colour",
                 "bodies/float/colour"},
         }) {
        CaseDir c;
        c.control("frequencies (0.5);\n").bodies(std::string("float\n{\n    ") + b.body + "\n}\n");
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "constant/bodies") << b.body;
        if (*b.path) {
            EXPECT_EQ(e.where().path, b.path) << b.body;
        }
        EXPECT_CONTAINS(e.what(), b.message);
    }
    CaseDir empty;
    empty.control("frequencies (0.5);\n").bodies("");
    EXPECT_CONTAINS(empty.error().what(), "found no bodies");
}

// The momentum matrix of a DOF subset uses only the inertia components of the rotations kept (about the centre
// of mass c, at the reference point o: the pitch-pitch term is Iyy + m ((xc - xo)^2 + (zc - zo)^2), the
// surge-pitch coupling m (zc - zo)); the others may be left out of the { Iyy ...; } form.
TEST(ModelBodies, InertiaMayOmitComponentsThatNoDofUses) {
    CaseDir omitted;
    omitted.control("frequencies (0.5);\n")
        .bodies(
            "float { mass 5; inertia { Iyy 7; } centreOfMass (1 0 -2); referencePoint (0 0 0);"
            " dofs (surge heave pitch); }\n");
    const CaseModel m = omitted.read();
    const MatrixX M = momentumMatrix(m.bodies[0]);
    ASSERT_EQ(M.rows(), 3);
    EXPECT_DOUBLE_EQ(M(2, 2), 7 + 5 * (1 * 1 + 2 * 2));  // 32
    EXPECT_DOUBLE_EQ(std::abs(M(0, 2)), 5 * 2.0);        // |m (zc - zo)| = 10
    EXPECT_DOUBLE_EQ(std::abs(M(1, 2)), 5 * 1.0);        // |m (xc - xo)| = 5
    EXPECT_DOUBLE_EQ(M(0, 0), 5);
    EXPECT_DOUBLE_EQ(M(0, 1), 0);
    // the same body with every component given (the others arbitrary) has the same momentum matrix
    CaseDir full;
    full.control("frequencies (0.5);\n")
        .bodies(
            "float { mass 5; inertia (100 3 -4 7 2 50); centreOfMass (1 0 -2); referencePoint (0 0 0);"
            " dofs (surge heave pitch); }\n");
    EXPECT_EQ(momentumMatrix(full.read().bodies[0]), M);
    bool noted = false;
    for (const std::string& n : m.notes)
        noted = noted || n.find("inertia omits Ixx Ixy Ixz Iyz Izz") != std::string::npos;
    EXPECT_TRUE(noted);

    // roll and pitch use Ixx, Ixy and Iyy: a missing one is an error naming it and the DOFs that use it
    CaseDir rollPitch;
    rollPitch.control("frequencies (0.5);\n")
        .bodies(
            "float\n{\n    mass 5;\n    inertia { Ixx 3; Iyy 7; }\n    centreOfMass (0 0 0);\n"
            "    dofs (roll pitch);\n}\n");
    const InputError e = rollPitch.error();
    EXPECT_EQ(e.where().file, "constant/bodies");
    EXPECT_EQ(e.where().firstLine, 5);  // line 1 is the header
    EXPECT_EQ(e.where().path, "bodies/float/inertia");
    EXPECT_CONTAINS(e.what(), "found no Ixy in inertia, expected it: the DOFs roll and pitch of body float use it");

    // the kept part must be positive semi-definite: Ixy^2 > Ixx Iyy is not
    CaseDir indefinite;
    indefinite.control("frequencies (0.5);\n")
        .bodies("float { mass 5; inertia { Ixx 1; Ixy 3; Iyy 1; } centreOfMass (0 0 0); dofs (roll pitch); }\n");
    EXPECT_CONTAINS(indefinite.error().what(), "expected a positive semi-definite tensor");
    CaseDir unknown;
    unknown.control("frequencies (0.5);\n")
        .bodies("float { mass 5; inertia { Iyy 7; Iyx 1; } centreOfMass (0 0 0); dofs (pitch); }\n");
    EXPECT_CONTAINS(unknown.error().what(), "found the unknown keyword Iyx");
}

// ------------------------------------------------------------------------------------------------ user forces

const std::string twoDofBody =
    "float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (heave pitch); forces (%s); }\n";

std::string bodyWithForces(const std::string& forces) {
    std::string s = twoDofBody;
    return s.replace(s.find("%s"), 2, forces);
}

TEST(ModelForces, ReactiveFullAndSparseFormsWithOrdersAndAliases) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(bodyWithForces("mooring spring"))
        .forces(
            "mooring\n"
            "{\n"
            "    type reactive;\n"
            "    order0 ((1 2) (3 4));\n"           // full, rows/cols (heave pitch)
            "    damping { pitch { heave 5; } }\n"  // order 1, sparse: equation pitch, variable heave
            "    order3 { heave { heave 0.5; pitch -2; } }\n"
            "    mass ((7 0) (0 8));\n"  // order 2
            "}\n"
            "spring { type reactive; stiffness { heave { heave 9; } } }\n"
            "unused { type reactive; order1 ((1 0) (0 1)); }\n");
    const CaseModel m = c.read();
    const Body& b = m.bodies[0];
    ASSERT_EQ(b.reactiveForces.size(), 2u);
    EXPECT_EQ(b.reactiveForces[0].name, "mooring");
    const std::vector<OrderMatrix>& o = b.reactiveForces[0].orders;
    ASSERT_EQ(o.size(), 4u);
    ASSERT_NE(findOrder(o, 0), nullptr);
    ASSERT_NE(findOrder(o, 1), nullptr);
    ASSERT_NE(findOrder(o, 2), nullptr);
    ASSERT_NE(findOrder(o, 3), nullptr);
    EXPECT_EQ(findOrder(o, 0)->k, (MatrixX(2, 2) << 1, 2, 3, 4).finished());
    EXPECT_EQ(findOrder(o, 1)->k, (MatrixX(2, 2) << 0, 0, 5, 0).finished());  // row pitch, column heave
    EXPECT_EQ(findOrder(o, 2)->k, (MatrixX(2, 2) << 7, 0, 0, 8).finished());
    EXPECT_EQ(findOrder(o, 3)->k, (MatrixX(2, 2) << 0.5, -2, 0, 0).finished());
    const std::vector<OrderMatrix>& s = b.reactiveForces[1].orders;
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].order, 0);
    EXPECT_EQ(s[0].k, (MatrixX(2, 2) << 9, 0, 0, 0).finished());
    EXPECT_EQ(m.maxOrder, 3);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_CONTAINS(m.warnings[0], "the force unused is used by no body");
}

TEST(ModelForces, OneOrderGivenTwiceIsAnError) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(bodyWithForces("bad"))
        .forces(
            "bad\n"
            "{\n"
            "    type reactive;\n"
            "    order1 ((1 0) (0 1));\n"   // line 5 of the file (the FoamFile header is line 1)
            "    damping ((2 0) (0 2));\n"  // line 6
            "}\n");
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/forces");
    EXPECT_EQ(e.where().firstLine, 6);
    EXPECT_EQ(e.where().path, "forces/bad/damping");
    EXPECT_CONTAINS(e.what(), "found order 1 given twice (as order1 at line 5 and as damping)");
}

TEST(ModelForces, ReactiveForceErrors) {
    struct Bad {
        const char* force;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"type reactive; order ((1 0) (0 1));", "found the unknown keyword order, expected type, order<N>"},
             Bad{"type reactive; order01 ((1 0) (0 1));", "found the unknown keyword order01"},
             Bad{"type reactive; orderX ((1 0) (0 1));", "found the unknown keyword orderX"},
             Bad{"type reactive; stiffness ((1 0) (0 1)); order0 ((1 0) (0 1));", "found order 0 given twice"},
             Bad{"type reactive; mass ((1 0) (0 1)); order2 ((1 0) (0 1));", "found order 2 given twice"},
             Bad{"type reactive;", "found no coefficients"},
             Bad{"type springy; order0 ((1 0) (0 1));", "found type springy, expected active, reactive or crossBody"},
             Bad{"order0 ((1 0) (0 1));", "keyword type is undefined in dictionary forces/f"},
             Bad{"type reactive; order0 ((1 0 0) (0 1 0) (0 0 1));", "found 3 rows, expected 2 rows of 2 numbers"},
             Bad{"type reactive; order0 { roll { heave 1; } }",
                 "found the DOF roll, but body float has only the DOFs (heave pitch)"},
             Bad{"type reactive; order0 { heave { wobble 1; } }", "found the unknown DOF 'wobble'"},
             Bad{"type reactive; order0 { heave { heave inf; } }", "found inf"},
         }) {
        CaseDir c;
        c.control("frequencies (0.5);\n").bodies(bodyWithForces("f")).forces(std::string("f { ") + b.force + " }\n");
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "constant/forces") << b.force;
        EXPECT_CONTAINS(e.what(), b.message);
    }
}

TEST(ModelForces, ForceListErrors) {
    struct Bad {
        const char* list;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"nope", "found the unknown force nope, expected a force defined in constant/forces"},
             Bad{"k k", "found the force k twice"},
             Bad{"pto", "found the crossBody force pto in forces, expected it in crossBodyForces"},
         }) {
        CaseDir c;
        c.control("frequencies (0.5);\n")
            .bodies(bodyWithForces(b.list))
            .forces("k { type reactive; order0 ((1 0) (0 1)); }\npto { type crossBody; order0 ((1 0) (0 1)); }\n");
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "constant/bodies") << b.list;
        EXPECT_EQ(e.where().path, "bodies/float/forces") << b.list;
        EXPECT_CONTAINS(e.what(), b.message);
    }
    CaseDir noFile;
    noFile.control("frequencies (0.5);\n").bodies(bodyWithForces("k"));
    EXPECT_CONTAINS(noFile.error().what(), "cannot find the file constant/forces");
}

const std::string twoBodies =
    "A { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge heave pitch); %s }\n"
    "B { mass 2; inertia (1 0 0 1 0 1); centreOfMass (5 0 0); dofs (heave yaw); }\n";

std::string twoBodiesWith(const std::string& extra) {
    std::string s = twoBodies;
    return s.replace(s.find("%s"), 2, extra);
}

TEST(ModelForces, CrossBodyForcesHaveTheOwnersRowsAndTheLinkedBodysColumns) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(twoBodiesWith("crossBodyForces { pto B; tether B; }"))
        .forces(
            "pto { type crossBody; order1 { heave { yaw -1.2e6; } pitch { heave 3; } } }\n"
            "tether { type crossBody; order0 ((1 2) (3 4) (5 6)); order4 { surge { heave 0.25; } } }\n");
    const CaseModel m = c.read();
    const Body& a = m.bodies[0];
    ASSERT_EQ(a.crossBodyForces.size(), 2u);
    const CrossBodyUserForce& pto = a.crossBodyForces[0];
    EXPECT_EQ(pto.name, "pto");
    EXPECT_EQ(pto.linkedBody, 1u);
    ASSERT_EQ(pto.orders.size(), 1u);
    EXPECT_EQ(pto.orders[0].order, 1);
    // 3 x 2: rows (surge heave pitch) of A, columns (heave yaw) of B.
    MatrixX expected = MatrixX::Zero(3, 2);
    expected(1, 1) = -1.2e6;  // A heave, B yaw
    expected(2, 0) = 3;       // A pitch, B heave
    EXPECT_EQ(pto.orders[0].k, expected);
    const CrossBodyUserForce& tether = a.crossBodyForces[1];
    ASSERT_NE(findOrder(tether.orders, 0), nullptr);
    EXPECT_EQ(findOrder(tether.orders, 0)->k, (MatrixX(3, 2) << 1, 2, 3, 4, 5, 6).finished());
    ASSERT_NE(findOrder(tether.orders, 4), nullptr);
    EXPECT_EQ(findOrder(tether.orders, 4)->k(0, 0), 0.25);
    EXPECT_EQ(m.maxOrder, 4);
    EXPECT_TRUE(m.bodies[1].crossBodyForces.empty());
}

TEST(ModelForces, CrossBodyErrors) {
    struct Bad {
        const char* links;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"crossBodyForces { pto C; }", "found the unknown body C"},
             Bad{"crossBodyForces { pto A; }", "found body A linked to itself"},
             Bad{"crossBodyForces { k B; }",
                 "found the reactive force k in crossBodyForces, expected a crossBody force"},
             Bad{"crossBodyForces { nope B; }", "found the unknown force nope"},
             Bad{"crossBodyForces { wrongColumn B; }", "found the DOF surge, but body B has only the DOFs (heave yaw)"},
             Bad{"crossBodyForces { wrongShape B; }", "found 2 rows, expected 3 rows of 2 numbers"},
         }) {
        CaseDir c;
        c.control("frequencies (0.5);\n")
            .bodies(twoBodiesWith(b.links))
            .forces(
                "pto { type crossBody; order1 { heave { yaw 1; } } }\n"
                "k { type reactive; order0 { heave { heave 1; } } }\n"
                "wrongColumn { type crossBody; order0 { heave { surge 1; } } }\n"
                "wrongShape { type crossBody; order0 ((1 2) (3 4)); }\n");
        EXPECT_CONTAINS(c.error().what(), b.message);
    }
}

TEST(ModelForces, ActiveConstantAndTabulatedForces) {
    CaseDir c;
    c.control("frequencies (0.1 0.7 1.0);\n")
        .bodies(
            "float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge heave pitch);"
            " forces (wind pump); }\n")
        .forces(
            "wind { type active; values { surge (1200 0); pitch (0 -3.5e4); } }\n"
            "pump { type active; frequencies (0.1 0.5 1.0); values { heave ((1 0) (2 0.5) (3 1)); } }\n");
    const CaseModel m = c.read();
    const Body& b = m.bodies[0];
    ASSERT_EQ(b.activeForces.size(), 2u);
    const ActiveUserForce& wind = b.activeForces[0];
    EXPECT_TRUE(wind.frequencies.empty());
    ASSERT_EQ(wind.values.rows(), 3);
    ASSERT_EQ(wind.values.cols(), 1);
    EXPECT_EQ(wind.values(0, 0), Complex(1200, 0));
    EXPECT_EQ(wind.values(1, 0), Complex(0, 0));  // no coefficient for heave: zero
    EXPECT_EQ(wind.values(2, 0), Complex(0, -3.5e4));
    const ActiveUserForce& pump = b.activeForces[1];
    EXPECT_EQ(pump.frequencies, (std::vector<double>{0.1, 0.5, 1.0}));
    ASSERT_EQ(pump.values.cols(), 3);
    EXPECT_EQ(pump.values(1, 1), Complex(2, 0.5));
    EXPECT_EQ(pump.values(1, 2), Complex(3, 1));
    EXPECT_EQ(pump.values(0, 1), Complex(0, 0));
}

TEST(ModelForces, TabulatedForceOutsideItsTableIsAnError) {
    CaseDir c;
    c.control("frequencies (0.05 0.5);\n")
        .bodies("float { mass 1; centreOfMass (0 0 0); dofs (heave); forces (pump); }\n")
        .forces(
            "pump\n{\n    type active;\n    frequencies (0.1 0.5 1.0);\n"  // line 5: the table
            "    values { heave ((1 0) (2 0.5) (3 1)); }\n}\n");
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/forces");
    EXPECT_EQ(e.where().firstLine, 5);
    EXPECT_EQ(e.where().path, "forces/pump/frequencies");
    EXPECT_CONTAINS(e.what(), "the run's frequency 0.05 rad/s is outside this table [0.1, 1]");
    EXPECT_CONTAINS(e.what(), "force pump on body float");

    // Within 1e-9 of the table's range (relative to it) counts as its end point: no error.
    CaseDir edge;
    edge.control("frequencies (1.0000000000001);\n")
        .bodies("float { mass 1; centreOfMass (0 0 0); dofs (heave); forces (pump); }\n")
        .forces("pump { type active; frequencies (0.1 0.5 1.0); values { heave ((1 0) (2 0.5) (3 1)); } }\n");
    EXPECT_NO_THROW(edge.read());
}

TEST(ModelForces, ActiveForceErrors) {
    struct Bad {
        const char* force;
        const char* message;
    };
    for (const Bad& b : {
             Bad{"type active; frequencies (0.1 1.0); values { heave ((1 0)); }",
                 "found 1 complex values, expected one per table frequency (2)"},
             Bad{"type active; frequencies (0.1 0.1 1.0); values { heave ((1 0) (1 0) (1 0)); }",
                 "expected strictly increasing frequencies"},
             Bad{"type active; values { roll (1 0); }", "found the DOF roll, but body float has only the DOFs (heave)"},
             Bad{"type active; values { heave 1; }", "found 1, expected '(' to start a complex number"},
             Bad{"type active; values { heave (1 nan); }", "found nan"},
             Bad{"type active; values { heave (1 0); } order0 ((1));", "found the unknown keyword order0"},
             Bad{"type active;", "keyword values is undefined in dictionary forces/f"},
         }) {
        CaseDir c;
        c.control("frequencies (0.5);\n")
            .bodies("float { mass 1; centreOfMass (0 0 0); dofs (heave); forces (f); }\n")
            .forces(std::string("f { ") + b.force + " }\n");
        const InputError e = c.error();
        EXPECT_EQ(e.where().file, "constant/forces") << b.force;
        EXPECT_CONTAINS(e.what(), b.message);
    }
}

TEST(ModelForces, OneForceListedBySeveralBodiesActsOnEach) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; centreOfMass (0 0 0); dofs (surge heave); forces (k); }\n"
            "B { mass 1; centreOfMass (0 0 0); dofs (heave); forces (k); }\n")
        .forces("k { type reactive; stiffness { heave { heave 3; } } }\n");
    const CaseModel m = c.read();
    ASSERT_EQ(m.bodies[0].reactiveForces.size(), 1u);
    ASSERT_EQ(m.bodies[1].reactiveForces.size(), 1u);
    EXPECT_EQ(m.bodies[0].reactiveForces[0].orders[0].k, (MatrixX(2, 2) << 0, 0, 0, 3).finished());
    EXPECT_EQ(m.bodies[1].reactiveForces[0].orders[0].k, (MatrixX(1, 1) << 3).finished());
}

TEST(ModelForces, OneCrossBodyForceLinkedToSeveralBodies) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; centreOfMass (0 0 0); dofs (heave); crossBodyForces { pto (B C); } }\n"
            "B { mass 1; centreOfMass (0 0 0); dofs (surge heave); }\n"
            "C { mass 1; centreOfMass (0 0 0); dofs (heave); }\n")
        .forces("pto { type crossBody; order1 { heave { heave -2; } } }\n");
    const CaseModel m = c.read();
    const Body& a = m.bodies[0];
    ASSERT_EQ(a.crossBodyForces.size(), 2u);
    EXPECT_EQ(a.crossBodyForces[0].linkedBody, 1u);
    EXPECT_EQ(a.crossBodyForces[0].orders[0].k, (MatrixX(1, 2) << 0, -2).finished());
    EXPECT_EQ(a.crossBodyForces[1].linkedBody, 2u);
    EXPECT_EQ(a.crossBodyForces[1].orders[0].k, (MatrixX(1, 1) << -2).finished());

    CaseDir twice;
    twice.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; centreOfMass (0 0 0); dofs (heave); crossBodyForces { pto (B B); } }\n"
            "B { mass 1; centreOfMass (0 0 0); dofs (heave); }\n")
        .forces("pto { type crossBody; order1 { heave { heave -2; } } }\n");
    const InputError e = twice.error();
    EXPECT_EQ(e.where().file, "constant/bodies");
    EXPECT_CONTAINS(e.what(), "found body B twice");
}

TEST(ModelBodies, BodyNamesMustBeUsableAsFileNames) {
    // A body's name names its table postProcessing/<quantity>/<body>.dat. The lexer accepts '/' inside a word,
    // so "a/b" is a valid keyword.
    // BUG (src/model/CaseModel.cpp, readCase): such a name is accepted, the whole run is solved, and only
    // the write fails ("writing the results failed: cannot write .../postProcessing/motion/a/b.dat"), with
    // no file, line or keyword. It should be an InputError when constant/bodies is read.
    CaseDir c;
    c.control("frequencies (0.5);\n").bodies("a/b { mass 1; centreOfMass (0 0 0); dofs (heave); }\n");
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/bodies");
    EXPECT_CONTAINS(e.what(), "a/b");
}

// ------------------------------------------------------------------------------------------------ hydroData

TEST(ModelHydro, DatabaseWithMoreDofsInAnotherOrder) {
    CaseDir c;
    c.control("frequencies (0.5);\ndirections (0 90);\n")
        .bodies(
            "float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 -0.72); dofs (pitch surge);"
            " hydroBody floatDb; }\n")
        .hydro("floatDb", hydroBody({"surge", "heave", "pitch"}, "(0 0 -0.72)", {"0.1", "1.0"}, {"0", "90"}));
    const CaseModel m = c.read();
    ASSERT_EQ(m.hydro.size(), 1u);
    EXPECT_EQ(m.hydro[0].name, "floatDb");
    EXPECT_EQ(m.hydro[0].file, "constant/hydroData/floatDb");
    EXPECT_EQ(m.bodies[0].hydro, 0);
    // Body pitch is database row 2, body surge database row 0.
    EXPECT_EQ(m.bodies[0].hydroIndex, (std::vector<Eigen::Index>{2, 0}));
    EXPECT_TRUE(noteContains(m, "read constant/hydroData/floatDb: 3 DOFs, 2 frequencies, 2 directions"));
}

TEST(ModelHydro, BodyDofMissingFromTheDatabaseIsAnError) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (heave roll); hydroBody db; }\n")
        .hydro("db", hydroBody({"surge", "heave", "pitch"}, "(0 0 0)", {"0.1", "1.0"}, {"0"}));
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/bodies");
    EXPECT_EQ(e.where().path, "bodies/float/hydroBody");
    EXPECT_CONTAINS(e.what(),
                    "found body float with the DOF roll that its database constant/hydroData/db does not cover");
}

TEST(ModelHydro, ReferencePointMismatchIsAnError) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 -0.72); referencePoint (0 0 0);"
            " hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 -0.72)", {"0.1", "1.0"}, {"0"}));
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/hydroData/db");
    EXPECT_EQ(e.where().path, "hydroData/db/referencePoint");
    EXPECT_CONTAINS(e.what(),
                    "found the database reference point (0 0 -0.72), which differs from the referencePoint "
                    "(0 0 0) of body float");

    // A difference of 1e-12 m is the same point.
    CaseDir same;
    same.control("frequencies (0.5);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 -0.72); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 -0.720000000001)", {"0.1", "1.0"}, {"0"}));
    EXPECT_NO_THROW(same.read());
}

TEST(ModelHydro, FrequencyOutsideTheDatabaseNamesBodyValueAndRange) {
    CaseDir c;
    c.control("frequencies (0.5 1.2);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.2", "1.0"}, {"0"}));
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/hydroData/db");
    EXPECT_EQ(e.where().path, "hydroData/db/frequencies");
    EXPECT_CONTAINS(e.what(),
                    "found the run's frequency 1.2 rad/s outside the hydrodynamic database of body float, "
                    "expected a frequency in its range [0.2, 1] rad/s");
}

TEST(ModelHydro, DirectionOutsideTheDatabaseNamesBodyValueAndRange) {
    CaseDir c;
    c.control("frequencies (0.5);\ndirections (0 180);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.2", "1.0"}, {"0", "90"}));
    const InputError e = c.error();
    EXPECT_EQ(e.where().path, "hydroData/db/directions");
    EXPECT_CONTAINS(e.what(),
                    "found the run's direction 180 degrees outside the hydrodynamic database of body float, "
                    "expected a direction in its range [0, 90] degrees");
}

TEST(ModelHydro, SymmetryXzServesTheMirroredHeadingsAndSaysSo) {
    CaseDir c;
    c.control("frequencies (0.5);\ndirections (0 270 315);\n")
        .bodies(
            "float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge heave pitch); hydroBody db; }\n")
        .hydro("db", hydroBody({"surge", "heave", "pitch"}, "(0 0 0)", {"0.2", "1.0"}, {"0", "90"}) + "symmetry xz;\n");
    const CaseModel m = c.read();
    EXPECT_EQ(m.hydro[0].symmetry, HydroSymmetry::xz);
    EXPECT_TRUE(noteContains(m, "read constant/hydroData/db: 3 DOFs, 2 frequencies, 2 directions, symmetry xz"));
    EXPECT_TRUE(noteContains(m,
                             "body float: directions by the symmetry xz of constant/hydroData/db (mirrored in "
                             "y = 0: sway, roll and yaw excitation reversed): 270 from 90, 315 from 45 degrees"));
    EXPECT_TRUE(m.warnings.empty());  // diagonal matrices, no odd DOF: nothing contradicts the symmetry

    // 0..90 mirrored covers 270..360, not 180.
    CaseDir out;
    out.control("frequencies (0.5);\ndirections (180);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.2", "1.0"}, {"0", "90"}) + "symmetry xz;\n");
    const InputError e = out.error();
    EXPECT_EQ(e.where().path, "hydroData/db/directions");
    EXPECT_CONTAINS(e.what(),
                    "found the run's direction 180 degrees outside the hydrodynamic database of body float, "
                    "expected a direction in its range [0, 90] degrees or, by its symmetry xz, the "
                    "mirrored range [270, 360] degrees (+ 360 k)");

    // Unit excitation in every DOF: sway, roll and yaw excited at heading 0 contradict the symmetry (one warning).
    CaseDir odd;
    odd.control("frequencies (0.5);\ndirections (0 270);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.2", "1.0"}, {"0", "90"}) + "symmetry xz;\n");
    const CaseModel w = odd.read();
    ASSERT_EQ(w.warnings.size(), 1u);
    EXPECT_CONTAINS(w.warnings[0],
                    "constant/hydroData/db: declares symmetry xz, but its data are not symmetric about "
                    "y = 0: the sway excitation at heading 0 degrees at 0.2 rad/s is 1, 1.00e+00");
    EXPECT_CONTAINS(w.warnings[0], "(the worst of 6 such entries)");
}

TEST(ModelHydro, ValuesWithin1e9OfADatabasePointSnapToIt) {
    // 90 must find the database direction stored as 89.99999999999999, and 0.3 the frequency stored as
    // 0.30000000000000004 (both within 1e-9 of the range).
    CaseDir c;
    c.control("frequencies (0.1 0.3);\ndirections (0 90);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.1", "0.30000000000000004"}, {"0", "89.99999999999999"}));
    const CaseModel m = c.read();
    EXPECT_EQ(m.hydro[0].directions.back(), 89.99999999999999);
    EXPECT_LT(m.hydro[0].directions.back(), 90.0);
    EXPECT_GT(m.hydro[0].frequencies.back(), 0.3);

    // Beyond the tolerance (1e-9 x 90 = 9e-8 degrees) it is outside.
    CaseDir beyond;
    beyond.control("frequencies (0.1);\ndirections (90.0000001);\n")
        .bodies("float { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); hydroBody db; }\n")
        .hydro("db", hydroBody(allSix, "(0 0 0)", {"0.1", "0.3"}, {"0", "90"}));
    EXPECT_CONTAINS(beyond.error().what(), "found the run's direction 90.0000001 degrees outside");
}

TEST(ModelHydro, CrossBodyBlocksLinkBodiesByDatabaseName) {
    const std::string toB =
        "crossBody { dbB { addedMass ( ((1 2) (3 4) (5 6)) ((1 2) (3 4) (5 6)) );"
        " damping ( ((0 0) (0 0) (0 0)) ((0 0) (0 0) (0 0)) ); } }\n";
    const std::string toNobody = "crossBody { ghost { addedMass ( ((1) (1)) ); damping ( ((1) (1)) ); } }\n";
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge heave pitch); hydroBody dbA; }\n"
            "B { mass 1; centreOfMass (5 0 0); dofs (heave); hydroBody dbB; }\n")
        .hydro("dbA", hydroBody({"surge", "heave", "pitch"}, "(0 0 0)", {"0.1", "1.0"}, {"0"}, toB))
        .hydro("dbB", hydroBody({"surge", "heave"}, "(5 0 0)", {"0.5"}, {"0"}, toNobody));
    const CaseModel m = c.read();
    ASSERT_EQ(m.hydroLinks.size(), 1u);
    EXPECT_EQ(m.hydroLinks[0].owner, 0u);
    EXPECT_EQ(m.hydroLinks[0].linked, 1u);
    EXPECT_EQ(m.hydroLinks[0].block, 0u);
    EXPECT_EQ(m.bodies[1].hydroIndex, (std::vector<Eigen::Index>{1}));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_CONTAINS(m.warnings[0], "crossBody ghost couples to a database that no body of the case uses");
}

TEST(ModelHydro, CrossBodyBlockWithTheWrongColumnCountIsAnError) {
    const std::string toB =
        "crossBody { dbB { addedMass ( ((1) (3) (5)) ((1) (3) (5)) );"
        " damping ( ((0) (0) (0)) ((0) (0) (0)) ); } }\n";
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; inertia (1 0 0 1 0 1); centreOfMass (0 0 0); dofs (surge heave pitch); hydroBody dbA; }\n"
            "B { mass 1; centreOfMass (5 0 0); dofs (heave); hydroBody dbB; }\n")
        .hydro("dbA", hydroBody({"surge", "heave", "pitch"}, "(0 0 0)", {"0.1", "1.0"}, {"0"}, toB))
        .hydro("dbB", hydroBody({"surge", "heave"}, "(5 0 0)", {"0.5"}, {"0"}));
    const InputError e = c.error();
    EXPECT_EQ(e.where().file, "constant/hydroData/dbA");
    EXPECT_CONTAINS(e.what(), "found cross-body matrices with 1 columns, expected 2 (one per DOF of dbB)");
}

TEST(ModelHydro, OneDatabasePerBodyAndTheFileMustExist) {
    CaseDir c;
    c.control("frequencies (0.5);\n")
        .bodies(
            "A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody db; }\n"
            "B { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody db; }\n")
        .hydro("db", hydroBody({"heave"}, "(0 0 0)", {"0.1", "1.0"}, {"0"}));
    EXPECT_CONTAINS(c.error().what(), "found hydroBody db, which body A uses already");

    CaseDir missing;
    missing.control("frequencies (0.5);\n").bodies("A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody db; }\n");
    const InputError e = missing.error();
    EXPECT_EQ(e.where().file, "constant/bodies");  // at the hydroBody, listing what there is
    EXPECT_EQ(e.where().firstLine, 2);             // line 1 is the header
    EXPECT_EQ(e.where().path, "bodies/A/hydroBody");
    EXPECT_CONTAINS(e.what(),
                    "found hydroBody db, which matches no database (there is no file constant/hydroData/db)"
                    "; constant/hydroData does not exist");
}

// ------------------------------------------------------------------------------------------------ database grid

TEST(ModelHydro, DatabaseGridTakesTheHydroDatasOwnFrequenciesAndDirections) {
    // The values as the database writes them (17 digits), not retyped: the run's grid is the database's, exactly.
    CaseDir c;
    c.control("frequencies database;\ndirections database;\n")
        .bodies(
            "A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody dbA; }\n"
            "B { mass 1; centreOfMass (5 0 0); dofs (heave); hydroBody dbB; }\n")
        .hydro("dbA", hydroBody({"heave"}, "(0 0 0)", {"0.10000000000000001", "0.52359877559829882", "1.5"},
                                {"0", "22.5", "89.99999999999999"}))
        .hydro("dbB", hydroBody({"surge", "heave"}, "(5 0 0)", {"0.10000000000000001", "0.52359877559829882", "1.5"},
                                {"0", "22.5", "89.99999999999999"}));
    const CaseModel m = c.read();
    EXPECT_EQ(m.control.frequencies, (std::vector<double>{0.10000000000000001, 0.52359877559829882, 1.5}));
    EXPECT_EQ(m.control.directions, (std::vector<double>{0, 22.5, 89.99999999999999}));
    EXPECT_TRUE(noteContains(m, "frequencies database: the 3 frequencies of constant/hydroData/dbA"));
    EXPECT_TRUE(noteContains(m, "directions database: the 3 directions of constant/hydroData/dbA"));
    EXPECT_TRUE(noteContains(m, "read system/controlDict: 3 frequencies, 3 directions"));

    // One of the two alone; the other stays as given.
    CaseDir one;
    one.control("frequencies (0.2 0.3);\ndirections database;\n")
        .bodies("A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody dbA; }\n")
        .hydro("dbA", hydroBody({"heave"}, "(0 0 0)", {"0.1", "0.5"}, {"-45", "45"}));
    const CaseModel m1 = one.read();
    EXPECT_EQ(m1.control.frequencies, (std::vector<double>{0.2, 0.3}));
    EXPECT_EQ(m1.control.directions, (std::vector<double>{-45, 45}));

    // A tabulated user force is resolved on the database's grid (forces are read after the databases): 1.5 rad/s
    // lies outside its table.
    CaseDir forced;
    forced.control("frequencies database;\n")
        .bodies("A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody dbA; forces (pump); }\n")
        .forces("pump { type active; frequencies (0.1 1.0); values { heave ((1 0) (3 0)); } }\n")
        .hydro("dbA", hydroBody({"heave"}, "(0 0 0)", {"0.5", "1.5"}, {"0"}));
    EXPECT_CONTAINS(forced.error().what(), "the run's frequency 1.5 rad/s is outside this table [0.1, 1]");
}

TEST(ModelHydro, DatabaseGridErrors) {
    // No database at all.
    CaseDir none;
    none.control("frequencies database;\n").bodies(oneBody);
    InputError e = none.error();
    EXPECT_EQ(e.where().file, "system/controlDict");
    EXPECT_EQ(e.where().firstLine, 2);
    EXPECT_EQ(e.where().path, "controlDict/frequencies");
    EXPECT_CONTAINS(e.what(), "found frequencies database, but no body of the case has a hydroBody database");

    CaseDir noneDir;
    noneDir.control("frequencies (1);\ndirections database;\n").bodies(oneBody);
    e = noneDir.error();
    EXPECT_EQ(e.where().path, "controlDict/directions");
    EXPECT_CONTAINS(e.what(), "found directions database, but no body of the case has a hydroBody database");

    // Two databases on different grids: both named, with the first value that differs.
    const std::string two =
        "A { mass 1; centreOfMass (0 0 0); dofs (heave); hydroBody dbA; }\n"
        "B { mass 1; centreOfMass (5 0 0); dofs (heave); hydroBody dbB; }\n";
    CaseDir count;
    count.control("frequencies database;\n")
        .bodies(two)
        .hydro("dbA", hydroBody({"heave"}, "(0 0 0)", {"0.1", "0.5", "1.5"}, {"0"}))
        .hydro("dbB", hydroBody({"heave"}, "(5 0 0)", {"0.1", "1.5"}, {"0"}));
    e = count.error();
    EXPECT_EQ(e.where().file, "system/controlDict");
    EXPECT_EQ(e.where().path, "controlDict/frequencies");
    EXPECT_CONTAINS(e.what(),
                    "found frequencies database, but constant/hydroData/dbA has 3 frequencies and "
                    "constant/hydroData/dbB has 2; expected all bodies' databases on one grid");

    CaseDir value;
    value.control("frequencies (0.2);\ndirections database;\n")
        .bodies(two)
        .hydro("dbA", hydroBody({"heave"}, "(0 0 0)", {"0.1", "1.5"}, {"0", "90"}))
        .hydro("dbB", hydroBody({"heave"}, "(5 0 0)", {"0.1", "1.5"}, {"0", "180"}));
    e = value.error();
    EXPECT_EQ(e.where().firstLine, 3);
    EXPECT_EQ(e.where().path, "controlDict/directions");
    EXPECT_CONTAINS(e.what(),
                    "found directions database, but value 2 of the directions is 90 degrees in "
                    "constant/hydroData/dbA and 180 degrees in constant/hydroData/dbB");

    // `database` is the only word a grid takes.
    CaseDir word;
    word.control("frequencies databases;\n").bodies(oneBody);
    EXPECT_EQ(word.error().where().path, "controlDict/frequencies");
}
