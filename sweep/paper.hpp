// The numbers of Kawasaki & Miyazaki, "Shear jamming and shear melting in mechanically trained
// frictionless particles" (../shared/reference/) that jamscope's figures and reproduction report
// compare with, in one place: draw and print them from here (format with %g: "0.8426"), never
// as literals of their own.
#pragma once

namespace jam::sweep::paper {

// The jamming density of sheared configurations, phi_J(gamma) at large gamma (Sec. 3.3, Figs.
// 5a, 5b and 7b).
inline constexpr double kPhiJS = 0.8426;
// The training's start density (Sec. 2).
inline constexpr double kStartPhi = 0.8395;
// phi_J0 tends to ~0.846 beyond phi_MAX = 1.2 (Sec. 3.1, Fig. 1b).
inline constexpr double kPhiJ0Limit = 0.846, kPhiJ0LimitFrom = 1.2;
// The state phi_J(gamma) is measured from (Fig. 5a).
inline constexpr double kPhiJGammaPhi = 0.843;

// A power law y = prefactor x^exponent.
struct Law {
    double prefactor, exponent;
};
inline constexpr Law kPressure{0.2866, 1.0266};       // Fig. 6a: P against phi - phi_J0
inline constexpr Law kShearModulus{0.2811, 0.487};    // Fig. 6b: G
inline constexpr Law kEnergy{325.14, 2.04703};        // Fig. 6c: U (C misprinted: a total energy)
inline constexpr double kYieldExponent = 1.01;        // Fig. 7b: sigma^Y against phi - phi_JS
inline constexpr Law kJammingDistanceP{0.3885, 1.05};       // Fig. 8a
inline constexpr Law kJammingDistanceSigma{0.0203, 1.01};   // Fig. 8b (gamma >= 0.01)

}  // namespace jam::sweep::paper
