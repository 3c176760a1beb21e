// The reference cases of docs/model.md §3, through phugoid::analyze, and guards against
// each misprint of the notes (§2). Printed values are compared to half a unit in their last digit.
#include <cmath>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;
using phugoid::Analysis;
using phugoid::analyze;

constexpr double rad_to_deg = 180.0 / pi;

phugoid::Perturbation speed_perturbation(double dV_mps) {
    phugoid::Perturbation p;
    p.dV_mps = dV_mps;
    return p;
}

// §3.1: Mirage III at sea level, 200 m/s, perturbed by dV = 2 m/s.
const Analysis& mirage_sea_level() {
    static const Analysis an = analyze(aircraft_case(mirage(), level_flight(0.0, 200.0), {speed_perturbation(2.0)}));
    return an;
}

// §3.4: Mirage III at 12 000 m, 200 m/s, perturbed by dV = 10 m/s, dH = 30 m.
const Analysis& mirage_12km() {
    phugoid::Perturbation p = speed_perturbation(10.0);
    p.dH_m = 30.0;
    static const Analysis an = analyze(aircraft_case(mirage(), level_flight(12000.0, 200.0), {p}));
    return an;
}

// §3.3: the Airbus matrix with initial conditions (a), (b), (c).
const Analysis& airbus_cases() {
    static const Analysis an = analyze(linear_case(
        airbus(), {perturbation(0.01, 0.0, 0.0), perturbation(0.0, 100.0, 0.0), perturbation(0.01, 10.0, 0.01745)}));
    return an;
}

const phugoid::VariableResponse& coefficients(const Analysis& an, std::size_t perturbation, std::size_t variable) {
    return an.responses.at(perturbation).variables.value().at(variable);
}

double wrap_360(double deg) {
    const double r = std::fmod(deg, 360.0);
    return r < 0.0 ? r + 360.0 : r;
}

enum : std::size_t { V = 0, H = 1, G = 2 };

TEST(ReferenceMirageSeaLevel, AtmosphereAndTrim) {
    const Analysis& an = mirage_sea_level();
    ASSERT_TRUE(an.ok());
    ASSERT_EQ(an.trim->status, phugoid::TrimStatus::ok);
    EXPECT_REL(an.atmosphere->density_kg_m3, 1.225, 1e-6);
    EXPECT_PRINTED(an.atmosphere->rho_H_per_m, -9.60028e-5);
    EXPECT_PRINTED(an.trim->alpha_rad * rad_to_deg, 2.12221);
    EXPECT_PRINTED(an.trim->CL, 0.0816234);
    EXPECT_PRINTED(an.trim->CD, 0.0176650);
    EXPECT_PRINTED(an.trim->thrust_N, 15591.2);
    EXPECT_PRINTED(an.trim->E_prime, 4.65770);
    EXPECT_EQ(an.trim->speed_mps, 200.0);
}

TEST(ReferenceMirageSeaLevel, MatrixA) {
    const Eigen::Matrix3d A = mirage_sea_level().model->A();
    EXPECT_PRINTED(A(0, 0), -0.02105471);
    EXPECT_EQ(A(0, 1), 0.0);
    EXPECT_PRINTED(A(0, 2), -0.04903325);
    EXPECT_EQ(A(1, 0), 0.0);
    EXPECT_EQ(A(1, 1), 0.0);
    EXPECT_EQ(A(1, 2), 200.0);
    EXPECT_PRINTED(A(2, 0), 0.09728629);
    EXPECT_PRINTED(A(2, 1), -4.707331e-6);
    EXPECT_EQ(A(2, 2), 0.0);
}

TEST(ReferenceMirageSeaLevel, MatrixB) {
    const auto B = mirage_sea_level().model->B();
    ASSERT_TRUE(B.has_value());
    EXPECT_PRINTED((*B)(0, 0), -0.08614539);
    EXPECT_PRINTED((*B)(0, 1), 0.01052736);
    EXPECT_EQ((*B)(1, 0), 0.0);
    EXPECT_EQ((*B)(1, 1), 0.0);
    EXPECT_PRINTED((*B)(2, 0), 1.323804);
    EXPECT_PRINTED((*B)(2, 1), 3.901068e-4);
}

TEST(ReferenceMirageSeaLevel, CharacteristicAndRoots) {
    const Analysis& an = mirage_sea_level();
    EXPECT_PRINTED(an.characteristic.A1, 0.0210547);
    EXPECT_PRINTED(an.characteristic.A2, 5.71173e-3);
    EXPECT_PRINTED(an.characteristic.A3, 1.98223e-5);
    ASSERT_EQ(an.roots.kind, phugoid::RootsKind::oscillatory);
    EXPECT_PRINTED(an.roots.s1, -3.50827e-3);
    EXPECT_PRINTED(an.roots.a, -8.77322e-3);
    EXPECT_PRINTED(an.roots.b, 0.0746539);
}

TEST(ReferenceMirageSeaLevel, ModeCharacteristics) {
    const phugoid::ModeCharacteristics& m = mirage_sea_level().modes;
    EXPECT_EQ(m.stability, phugoid::Stability::stable);
    EXPECT_PRINTED(m.period_s, 84.1642);
    // The spec prints 0.116716; -a/omega_n = 0.1167155 (an independent 40-digit computation), which
    // rounds to 0.116715: the spec's last digit is off by 0.5, so compare to 1e-5 relative.
    EXPECT_REL(m.damping_ratio, 0.116716, 1e-5);
    EXPECT_PRINTED(m.natural_frequency_rad_s, 0.0751676);
    EXPECT_PRINTED(m.time_to_half_s, 79.0071);
    EXPECT_PRINTED(m.time_to_half_aperiodic_s, 197.575);
    EXPECT_FALSE(m.time_to_double_s.has_value());
    EXPECT_FALSE(m.time_to_double_aperiodic_s.has_value());
}

TEST(ReferenceMirageSeaLevel, Approximations) {
    const phugoid::Approximations& ap = mirage_sea_level().approximations;
    EXPECT_PRINTED(ap.s1.approx, -3.47046e-3);
    EXPECT_PRINTED(ap.s1.rel_error(), -1.08e-2);  // -1.08 %
    EXPECT_PRINTED(ap.a.approx, -8.79213e-3);
    EXPECT_PRINTED(ap.a.rel_error(), 2.15e-3);  // +0.215 %
    EXPECT_PRINTED(ap.b.approx, 0.0746552);
    EXPECT_PRINTED(ap.b_sqrtA2.approx, 0.075576);
    EXPECT_PRINTED(ap.period_s.approx, 82.8603);
    EXPECT_PRINTED(ap.period_lanchester_s.approx, 90.6096);
    EXPECT_PRINTED(ap.period_s.exact, 84.1642);
    EXPECT_PRINTED(ap.period_lanchester_s.exact, 84.1642);
}

TEST(ReferenceMirageSeaLevel, RelativeErrorsAreSignedApproxMinusExactOverExact) {
    // Guards against |error|, or (exact - approx)/approx: s1's approximation is smaller in magnitude.
    const phugoid::Approximations& ap = mirage_sea_level().approximations;
    for (const phugoid::Estimate* e : {&ap.s1, &ap.a, &ap.b, &ap.b_sqrtA2, &ap.period_s, &ap.period_lanchester_s,
                                       &ap.s1_physical, &ap.a_physical, &ap.damping_ratio}) {
        ASSERT_TRUE(e->approx && e->exact && e->rel_error());
        EXPECT_REL(*e->rel_error(), (*e->approx - *e->exact) / *e->exact, 1e-12);
    }
    EXPECT_LT(*ap.s1.rel_error(), 0.0);
    EXPECT_GT(*ap.a.rel_error(), 0.0);
    EXPECT_EQ(*ap.s1.exact, mirage_sea_level().roots.s1);
    EXPECT_EQ(*ap.a.exact, mirage_sea_level().roots.a);
    EXPECT_EQ(*ap.b.exact, mirage_sea_level().roots.b);
}

TEST(ReferenceMirageSeaLevel, PhysicalParameterApproximations) {
    // docs/model.md §1 written out with the spec's E' and rho_H (not printed in §3.1).
    const double speed = 200.0, E = 4.65769799701, rho_H = -9.60028415e-5;
    const double stiffness = 2.0 * g0 / (speed * speed) - rho_H;
    const phugoid::Approximations& ap = mirage_sea_level().approximations;
    EXPECT_REL(ap.s1_physical.approx, g0 * rho_H * 2.0 / (speed * E * stiffness), 1e-8);
    EXPECT_REL(ap.a_physical.approx, g0 / (2.0 * speed * E) * (-2.0 * rho_H / stiffness - 2.0), 1e-8);
    EXPECT_REL(ap.damping_ratio.approx, 1.0 / (std::sqrt(2.0) * E), 1e-8);
}

TEST(ReferenceMirageSeaLevel, GuardsMisprint4A1) {
    // Misprint #4: the notes print A1 = 0.0216.
    const double A1 = mirage_sea_level().characteristic.A1;
    EXPECT_PRINTED(A1, 0.021055);
    EXPECT_GT(std::abs(A1 - 0.0216), 5e-4);
}

TEST(ReferenceMirageSeaLevel, GuardsMisprints5And6DecayFactors) {
    // Misprint #5: 0.122 is e^{s1 t} at 10 min, not 4 min; #6: the oscillation at 5T is 0.0249, not 0.015.
    const Analysis& an = mirage_sea_level();
    EXPECT_PRINTED(std::exp(an.roots.s1 * 240.0), 0.431);
    EXPECT_PRINTED(std::exp(an.roots.s1 * 600.0), 0.122);
    EXPECT_PRINTED(std::exp(an.roots.a * 5.0 * *an.modes.period_s), 0.0249);
}

TEST(ReferenceMirageSeaLevel, GuardsMisprint7ApproximateA) {
    // Misprint #7: the notes print the approximate a as -9.795e-3.
    const double a = *mirage_sea_level().approximations.a.approx;
    EXPECT_PRINTED(a, -8.792e-3);
    EXPECT_GT(std::abs(a - -9.795e-3), 9e-4);
    EXPECT_LT(std::abs(*mirage_sea_level().approximations.a.rel_error()), 0.003);  // "0.2 % from exact"
}

TEST(ReferenceMirageSeaLevel, GuardsMisprint2BUsesRhoSVOver2m) {
    // Misprint #2: rho S V^2 C_Lalpha/(2m) (not 1/s) instead of rho S V C_Lalpha/(2m), and the sign of
    // the tan term of U_alpha. Literal inputs: rho 1.225, S 36, m 7400, V 200.
    const Analysis& an = mirage_sea_level();
    const double aero = 1.225 * 36.0 * 200.0 / (2.0 * 7400.0);
    const double gVE = g0 / (200.0 * an.trim->E_prime);
    const double t = std::tan(an.trim->alpha_rad);
    const double CL_alpha = (180.0 / 26.0) / pi;
    const double CD_alpha = 2.0 * 0.4 * an.trim->CL * CL_alpha;
    EXPECT_REL(*an.model->Gamma_alpha, aero * CL_alpha + gVE, 1e-6);
    EXPECT_REL(*an.model->U_alpha, -(aero * CD_alpha + gVE * t), 1e-6);
    EXPECT_LT(std::abs(*an.model->Gamma_alpha), 2.0);  // 200x bigger with the misprint
}

TEST(ReferenceMirageSeaLevel, GuardsMisprints1And9TrimRelations) {
    // Misprint #1: F_e cos(alpha_e) = q S C_D = m g/E' (not q S C_D - m g/E');
    // #9: V_e^2 (not V_e) = 2 m g/(rho S (C_L + C_D tan)).
    const Analysis& an = mirage_sea_level();
    const double qS = 0.5 * 1.225 * 200.0 * 200.0 * 36.0;
    const double weight = 7400.0 * g0;
    EXPECT_REL(an.trim->thrust_N * std::cos(an.trim->alpha_rad), qS * an.trim->CD, 1e-6);
    EXPECT_REL(an.trim->thrust_N * std::cos(an.trim->alpha_rad), weight / an.trim->E_prime, 1e-12);
    const double V2 = 2.0 * weight /
                      (an.atmosphere->density_kg_m3 * 36.0 * (an.trim->CL + an.trim->CD * std::tan(an.trim->alpha_rad)));
    EXPECT_REL(V2, 200.0 * 200.0, 1e-12);
}

TEST(ReferenceMirageSeaLevel, ResponseToTwoMetresPerSecond) {
    // dV = 2 m/s is stored as dV/V_e = 0.01.
    const Analysis& an = mirage_sea_level();
    ASSERT_EQ(an.responses.size(), 1u);
    EXPECT_REL(an.responses[0].x0(0), 0.01, 1e-15);
    EXPECT_EQ(an.responses[0].x0(1), 0.0);
    EXPECT_EQ(an.responses[0].x0(2), 0.0);
    EXPECT_TRUE(an.responses[0].variables.has_value());
}

TEST(ReferenceConstantDensity, CharacteristicAndRoots) {
    phugoid::Condition c = level_flight(0.0, 200.0);
    c.atmosphere = phugoid::AtmosphereModel::constant_density;
    const Analysis an = analyze(aircraft_case(mirage(), c));
    ASSERT_TRUE(an.ok());
    EXPECT_EQ(an.atmosphere->rho_H_per_m, 0.0);
    EXPECT_PRINTED(an.characteristic.A1, 0.0210547);
    EXPECT_PRINTED(an.characteristic.A2, 4.770263e-3);
    EXPECT_EQ(an.characteristic.A3, 0.0);
    EXPECT_EQ(an.roots.kind, phugoid::RootsKind::oscillatory);
    EXPECT_EQ(an.roots.s1, 0.0);  // exactly: a root at the origin is legal
    EXPECT_PRINTED(an.roots.a, -0.01052736);
    EXPECT_PRINTED(an.roots.b, 0.06826007);
    EXPECT_PRINTED(an.modes.period_s, 92.04774);
    // Neither a half nor a doubling time for a root at the origin (no division by zero).
    EXPECT_FALSE(an.modes.time_to_half_aperiodic_s.has_value());
    EXPECT_FALSE(an.modes.time_to_double_aperiodic_s.has_value());
    EXPECT_EQ(an.modes.stability, phugoid::Stability::neutral);
}

TEST(ReferenceAirbus, CharacteristicAndRootsWithCorrectedGammaH) {
    const Analysis& an = airbus_cases();
    ASSERT_TRUE(an.ok());
    EXPECT_FALSE(an.trim.has_value());
    EXPECT_PRINTED(an.characteristic.A1, 5.88707e-3);
    EXPECT_PRINTED(an.characteristic.A2, 5.96056e-3);
    // The spec prints 6.95434e-6, but A3 = V U_V Gamma_H = 200 (5.88707e-3)(5.90646e-6) = 6.954349e-6
    // rounds to 6.95435e-6 (the spec's last digit is truncated): compare to 2e-6 relative.
    EXPECT_REL(an.characteristic.A3, 6.95434e-6, 2e-6);
    EXPECT_REL(an.characteristic.A3, 200.0 * 5.88707e-3 * 5.90646e-6, 1e-14);
    ASSERT_EQ(an.roots.kind, phugoid::RootsKind::oscillatory);
    EXPECT_PRINTED(an.roots.s1, -1.16781e-3);
    EXPECT_PRINTED(an.roots.a, -2.35963e-3);
    EXPECT_PRINTED(an.roots.b, 0.0771329);
}

TEST(ReferenceAirbus, GuardsMisprints10And11PrintedGammaH) {
    // Misprint #10: the notes' Gamma_H = -5.190645e-6 does not give the printed roots; #11: A3 is 0.69543e-5.
    const Analysis an = analyze(linear_case(airbus(airbus_Gamma_H_printed)));
    EXPECT_PRINTED(an.characteristic.A2, 5.81739e-3);
    EXPECT_PRINTED(an.characteristic.A3, 6.11154e-6);
    EXPECT_PRINTED(an.roots.s1, -1.05148e-3);
    EXPECT_PRINTED(an.roots.a, -2.41779e-3);
    EXPECT_PRINTED(an.roots.b, 0.0762002);
    EXPECT_REL(airbus_cases().characteristic.A3, 0.69543e-5, 1e-5);
    // The corrected Gamma_H is (g/V) rho_H(9000 m).
    EXPECT_REL(g0 / 200.0 * -1.20458170e-4, airbus_Gamma_H, 1e-6);
}

TEST(ReferenceAirbus, CaseAFreeResponseTable) {
    const Analysis& an = airbus_cases();
    ASSERT_EQ(an.responses.size(), 3u);
    const auto& v = coefficients(an, 0, V);
    EXPECT_PRINTED(v.A, 1.98736e-3);
    EXPECT_PRINTED(v.B, 8.01264e-3);
    EXPECT_PRINTED(v.C, -4.88028e-4);
    EXPECT_PRINTED(v.K, 8.02749e-3);
    EXPECT_PRINTED(*v.psi_rad * rad_to_deg, 93.4854);
    EXPECT_PRINTED(*v.psi_cos_rad * rad_to_deg, -3.48542);

    const auto& h = coefficients(an, 0, H);
    EXPECT_PRINTED(h.A, 32.7580);
    EXPECT_PRINTED(h.B, -32.7580);
    EXPECT_PRINTED(h.C, -0.506163);
    EXPECT_PRINTED(h.K, 32.7619);
    EXPECT_PRINTED(*h.psi_rad * rad_to_deg, -90.8852);
    EXPECT_PRINTED(*h.psi_cos_rad * rad_to_deg, -179.115);

    const auto& g = coefficients(an, 0, G);
    EXPECT_PRINTED(g.A, -1.91275e-4);
    EXPECT_PRINTED(g.B, 1.91275e-4);
    EXPECT_PRINTED(g.C, 1.26396e-2);
    EXPECT_PRINTED(g.K, 1.26410e-2);
    // The spec prints 0.866993 deg; 90 - 89.1330060 = 0.8669940, which rounds to 0.866994: 2e-6 relative.
    EXPECT_REL(*g.psi_rad * rad_to_deg, 0.866993, 2e-6);
    EXPECT_PRINTED(*g.psi_cos_rad * rad_to_deg, 89.1330);
}

TEST(ReferenceAirbus, CaseARatiosAndPhase) {
    const Analysis& an = airbus_cases();
    const auto& v = coefficients(an, 0, V);
    const auto& h = coefficients(an, 0, H);
    EXPECT_PRINTED(h.A / v.A, 16483.2);
    EXPECT_PRINTED(*h.K / *v.K, 4081.21);
    EXPECT_PRINTED(wrap_360((*h.psi_cos_rad - *v.psi_cos_rad) * rad_to_deg), 184.371);
}

TEST(ReferenceAirbus, GuardsMisprint12AH) {
    // Misprint #12: the notes print A_H = 3.2788e1; with dH0 = 0, A_H = -B_H = 3.2758e1.
    const auto& h = coefficients(airbus_cases(), 0, H);
    EXPECT_REL(h.A, -*h.B, 1e-12);
    EXPECT_PRINTED(h.A, 3.2758e1);
    EXPECT_GT(std::abs(h.A - 32.788), 0.02);
}

TEST(ReferenceAirbus, GuardsMisprint13PhaseConventions) {
    // Misprint #13: the notes' table phases are atan2(C, B) (cosine form); the sine form is 90 deg - that.
    const Analysis& an = airbus_cases();
    for (std::size_t i : {V, H, G}) {
        SCOPED_TRACE(testing::Message() << "variable " << i);
        const auto& x = coefficients(an, 0, i);
        EXPECT_REL(*x.psi_cos_rad, std::atan2(*x.C, *x.B), 1e-14);
        EXPECT_REL(*x.psi_rad, std::atan2(*x.B, *x.C), 1e-14);
    }
    // Not the notes' -3.48842 deg for psi_V.
    EXPECT_GT(std::abs(*coefficients(an, 0, V).psi_cos_rad * rad_to_deg - -3.48842), 2e-3);
}

TEST(ReferenceAirbus, CasesBAndCCoefficients) {
    const Analysis& an = airbus_cases();
    const auto& hb = coefficients(an, 1, H);
    // The spec prints A_H = 80.2191 and B_H = 19.7809; A_H = 80.219047 (40-digit computation) rounds to
    // 80.2190 and B_H = 100 - A_H = 19.780953 to 19.7810: the spec's last digits are off, so 1e-6 and
    // 5e-6 relative.
    EXPECT_REL(hb.A, 80.2191, 1e-6);
    EXPECT_REL(hb.B, 19.7809, 5e-6);
    EXPECT_REL(hb.A + *hb.B, 100.0, 1e-12);
    EXPECT_PRINTED(hb.C, 1.81967);
    const auto& vc = coefficients(an, 2, V);
    EXPECT_PRINTED(vc.A, 2.64194e-3);
    EXPECT_PRINTED(vc.B, 7.35806e-3);
    EXPECT_PRINTED(vc.C, -1.15911e-2);
}

TEST(ReferenceAirbus, CasesBAndCShareRatiosAndPhaseDifferences) {
    // The notes' "exercicio extra": the mode shapes do not depend on the initial condition.
    const Analysis& an = airbus_cases();
    for (std::size_t k : {std::size_t{1}, std::size_t{2}}) {
        SCOPED_TRACE(testing::Message() << "case " << (k == 1 ? "b" : "c"));
        const auto& v = coefficients(an, k, V);
        const auto& h = coefficients(an, k, H);
        const auto& g = coefficients(an, k, G);
        EXPECT_PRINTED(h.A / v.A, 16483.2);
        EXPECT_PRINTED(*h.K / *v.K, 4081.21);
        EXPECT_PRINTED(wrap_360((*h.psi_cos_rad - *v.psi_cos_rad) * rad_to_deg), 184.371);
        const auto& v0 = coefficients(an, 0, V);
        const auto& g0v = coefficients(an, 0, G);
        EXPECT_REL(g.A / v.A, g0v.A / v0.A, 1e-9);
        EXPECT_REL(*g.K / *v.K, *g0v.K / *v0.K, 1e-9);
        EXPECT_REL(wrap_360((*g.psi_rad - *v.psi_rad) * rad_to_deg), wrap_360((*g0v.psi_rad - *v0.psi_rad) * rad_to_deg),
                   1e-9);
    }
}

TEST(ReferenceMirage12km, AtmosphereAndTrim) {
    const Analysis& an = mirage_12km();
    ASSERT_TRUE(an.ok());
    EXPECT_PRINTED(an.atmosphere->density_kg_m3, 0.3108278);
    EXPECT_REL(an.atmosphere->temperature_K, 216.65, 1e-14);
    EXPECT_PRINTED(an.atmosphere->rho_H_per_m, -1.576885e-4);
    EXPECT_PRINTED(an.trim->alpha_rad * rad_to_deg, 8.224128);
    EXPECT_PRINTED(an.trim->CL, 0.3163126);
    EXPECT_PRINTED(an.trim->CD, 0.05502147);
    EXPECT_PRINTED(an.trim->thrust_N, 12441.53);
    EXPECT_PRINTED(an.trim->E_prime, 5.893427);
}

TEST(ReferenceMirage12km, CharacteristicAndRoots) {
    // Also guards misprint #15: the notes' roots (-0.00409, -0.006125, 0.07813) are not ISA's.
    const Analysis& an = mirage_12km();
    EXPECT_PRINTED(an.characteristic.A1, 0.01663998);
    EXPECT_PRINTED(an.characteristic.A2, 6.23699e-3);
    EXPECT_PRINTED(an.characteristic.A3, 2.5732e-5);
    EXPECT_PRINTED(an.roots.s1, -4.16034e-3);
    EXPECT_PRINTED(an.roots.a, -6.23982e-3);
    EXPECT_PRINTED(an.roots.b, 0.0783973);
}

TEST(ReferenceMirage12km, FreeResponseCoefficients) {
    // dV [m/s] = 200 x the V_hat coefficients, gamma in degrees.
    const Analysis& an = mirage_12km();
    ASSERT_EQ(an.responses.size(), 1u);
    EXPECT_REL(an.responses[0].x0(0), 0.05, 1e-15);
    EXPECT_EQ(an.responses[0].x0(1), 30.0);
    const auto& v = coefficients(an, 0, V);
    EXPECT_PRINTED(200.0 * v.A, 2.912269);
    EXPECT_PRINTED(200.0 * *v.B, 7.087731);
    EXPECT_PRINTED(200.0 * *v.C, -1.403845);
    const auto& h = coefficients(an, 0, H);
    EXPECT_PRINTED(h.A, 178.1615);
    EXPECT_PRINTED(*h.B, -148.1615);
    EXPECT_PRINTED(*h.C, -2.337944);
    const auto& g = coefficients(an, 0, G);
    EXPECT_PRINTED(rad_to_deg * g.A, -0.2123418);
    EXPECT_PRINTED(rad_to_deg * *g.B, 0.2123418);
    EXPECT_PRINTED(rad_to_deg * *g.C, 3.331764);
}

TEST(ReferenceMirage12km, GuardsMisprint14UnitsSlip) {
    // Misprint #14: the notes entered dV_hat0 = 10 instead of 10/200, giving 2.5492 e^{s1 t} and 31234 e^{s1 t}.
    const Analysis& an = mirage_12km();
    const auto& v = coefficients(an, 0, V);
    const auto& h = coefficients(an, 0, H);
    EXPECT_LT(std::abs(v.A), 0.1);
    EXPECT_GT(std::abs(v.A - 2.5492), 2.0);
    EXPECT_LT(std::abs(h.A), 1000.0);
    EXPECT_REL(v.A + *v.B, 0.05, 1e-12);
    EXPECT_REL(h.A + *h.B, 30.0, 1e-12);
}

TEST(ReferenceRocket, GuardsMisprint8RocketDamping) {
    // Misprint #8: for a rocket (n_V = n_rho = 0) a = -g/(V_e E'), not -(g/(V_e E')) rho_H. Here A3 = 0,
    // so the pair is exactly the quadratic's and its approximation is exact too.
    phugoid::Aircraft ac = mirage();
    ac.engine = phugoid::Engine{0.0, 0.0, "rocket"};
    const Analysis an = analyze(aircraft_case(ac, level_flight(0.0, 200.0)));
    ASSERT_TRUE(an.ok());
    const double expected = -g0 / (200.0 * an.trim->E_prime);
    EXPECT_REL(an.roots.a, expected, 1e-12);
    EXPECT_REL(an.approximations.a_physical.approx, expected, 1e-12);
    // A3 = g^2 rho_H (n_V - 2 n_rho)/(V E') = 0 up to the rounding of V (U_V Gamma_H - U_H Gamma_V).
    EXPECT_LT(std::abs(an.characteristic.A3), 1e-18);
    EXPECT_LT(std::abs(an.roots.s1), 1e-15);
}

}  // namespace
