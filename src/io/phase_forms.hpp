// The two conventions for a phugoid phase difference. The code's sine form x = K e^{at} sin(bt + psi)
// gives differences in (-180, 180]; the notes write x = K e^{at} cos(bt - psi_cos), psi_cos = 90 deg - psi,
// so a cosine-form difference is minus the sine-form one, and the notes print it in [0, 360).
#pragma once

#include <cmath>
#include <optional>

namespace phugoid::io {

inline std::optional<double> cosine_form_difference_deg(const std::optional<double>& sine_form_deg) {
    if (!sine_form_deg) return std::nullopt;
    const double d = std::fmod(-*sine_form_deg, 360.0);
    return d < 0.0 ? d + 360.0 : d + 0.0;  // + 0.0: no -0
}

}  // namespace phugoid::io
