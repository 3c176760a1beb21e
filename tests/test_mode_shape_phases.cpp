// The mode-shape phases in both conventions: the sine form the code computes and the notes'
// cosine form, so the notes' Airbus numbers can be found in the report; each row says which
// difference it holds.
#include <string>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/phase_forms.hpp"
#include "io/render.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

phugoid::Case airbus_case() {
    return phugoid::io::load_case({{config("airbus-linear.yaml")}}, {});
}

TEST(PhaseForms, CosineFormIsTheNegatedDifferenceIn0To360) {
    EXPECT_DOUBLE_EQ(*phugoid::io::cosine_form_difference_deg(-91.75), 91.75);
    EXPECT_DOUBLE_EQ(*phugoid::io::cosine_form_difference_deg(175.63), 184.37);
    EXPECT_DOUBLE_EQ(*phugoid::io::cosine_form_difference_deg(180.0), 180.0);
    EXPECT_EQ(*phugoid::io::cosine_form_difference_deg(0.0), 0.0);
    EXPECT_FALSE(phugoid::io::cosine_form_difference_deg(std::nullopt).has_value());
}

// The notes' Airbus table (cosine form): psi_H - psi_gamma = 91.7522, psi_gamma - psi_V = 92.6184,
// psi_H - psi_V = 184.37 deg. Guards against the report printing only -91.75 and 175.63.
TEST(PhaseForms, AirbusJsonHasTheNotesPhases) {
    const nlohmann::json j = phugoid::io::analysis_json(phugoid::analyze(airbus_case()));
    const nlohmann::json& p = j["mode_shapes"]["phugoid"];
    EXPECT_NEAR(p["phase_H_minus_gamma_cosine_form_deg"].get<double>(), 91.7522, 5e-4);
    EXPECT_NEAR(p["phase_gamma_minus_V_cosine_form_deg"].get<double>(), 92.6184, 5e-4);
    EXPECT_NEAR(p["phase_H_minus_V_cosine_form_deg"].get<double>(), 184.37, 5e-3);
    EXPECT_NEAR(p["phase_H_minus_gamma_deg"].get<double>(), -91.7522, 5e-4);
}

// Guards against the row V/γ holding ψ_γ − ψ_V unlabelled: every row names its difference.
TEST(PhaseForms, AirbusTableLabelsEachDifferenceAndPrintsBothForms) {
    const auto r = run({"analyze", config("airbus-linear.yaml"), "--format", "table"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto row_of = [&](const std::string& label) {
        const std::size_t at = r.out.find(label);
        if (at == std::string::npos) return std::string();
        const std::size_t begin = r.out.rfind('\n', at) + 1;
        return r.out.substr(begin, r.out.find('\n', at) - begin);
    };
    const std::string hv = row_of("ψ_H − ψ_V"), hg = row_of("ψ_H − ψ_γ"), gv = row_of("ψ_γ − ψ_V");
    EXPECT_NE(hv.find("H/V"), std::string::npos) << hv;
    EXPECT_NE(hv.find("184.37"), std::string::npos) << hv;
    EXPECT_NE(hv.find("175.62"), std::string::npos) << hv;
    EXPECT_NE(hg.find("H/γ"), std::string::npos) << hg;
    EXPECT_NE(hg.find("91.752"), std::string::npos) << hg;
    EXPECT_NE(hg.find("-91.752"), std::string::npos) << hg;
    EXPECT_NE(gv.find("V/γ"), std::string::npos) << gv;
    EXPECT_NE(gv.find("92.618"), std::string::npos) << gv;
}

}  // namespace
