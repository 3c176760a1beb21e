// The notes' Airbus worked example (§10.3) from the shipped configs: configs/airbus-linear.yaml
// gives the notes' CG-model values to their printed digits; configs/airbus.yaml (the airplane,
// with S = 260 m^2 assumed) shares the entries of their A matrix that do not depend on its polar.
#include <string>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

Analysis analyze_config(const std::string& name) { return analyze(io::load_case({io::CaseSource{config(name)}}, {})); }

TEST(AirbusConfigs, LinearModelGivesTheNotesPrintedCharacteristicAndRoots) {
    const Analysis an = analyze_config("airbus-linear.yaml");
    ASSERT_TRUE(an.ok());
    EXPECT_PRINTED(an.characteristic.A1, 0.58871e-2);
    EXPECT_PRINTED(an.characteristic.A2, 0.59606e-2);
    EXPECT_PRINTED(an.characteristic.A3, 0.69543e-5);  // printed 0.69543e-6 (misprint #11)
    ASSERT_EQ(an.roots.kind, RootsKind::oscillatory);
    EXPECT_PRINTED(an.roots.s1, -1.1678e-3);
    EXPECT_PRINTED(an.roots.a, -2.35963e-3);
    // The notes print b = 7.71328e-2, their last digit cut rather than rounded (b = 0.07713287).
    EXPECT_NEAR(an.roots.b, 7.71328e-2, 1e-7);
    EXPECT_GT(an.roots.b, 7.71328e-2);
}

TEST(AirbusConfigs, AirplaneSharesTheNotesMatrixEntriesThatDoNotDependOnThePolar) {
    const Analysis an = analyze_config("airbus.yaml");
    ASSERT_TRUE(an.ok());
    ASSERT_TRUE(an.model.has_value());
    EXPECT_PRINTED(an.model->U_gamma, -4.90333e-2);  // -g/V_e at 200 m/s
    EXPECT_EQ(an.model->U_H, 0.0);                    // thrust ~ rho (n_rho = 1), as in the notes' matrix
    EXPECT_PRINTED(an.model->Gamma_H, -5.90646e-6);  // (g/V_e) rho_H(9000 m), the corrected entry
    // U_V and Gamma_V depend on E': the notes' U_V needs E' = 16.7, above this polar's maximum
    // C_L/C_D = 1/(2 sqrt(C_D0 k)) = 15.43 (plus tan alpha_e < 0.1).
    EXPECT_LT(an.trim->E_prime, 15.43 + 0.1);
}

}  // namespace
}  // namespace phugoid::test
