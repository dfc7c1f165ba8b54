#pragma once
// The directional albedo E_s(mu, roughness, eta) of the dielectric GGX lobe: the fraction of light arriving
// at cos(theta) = mu that the rough specular reflection returns (Fresnel for eta, Smith G2 included).
//
// Why: glTF's reference mix weights the diffuse lobe by 1 - F(VdotH) (glTF 2.0 Appendix B), which is not
// energy conserving: a white glossy dielectric seen at grazing angles returns up to 1.6x the light it receives
// (measured with this BSDF at roughness 0.1, cos 0.05). Weighting the diffuse and transmission lobes by
// 1 - E_s(wo) instead ("albedo scaling", Kelemen and Szirmay-Kalos 2001; Kulla and Conty 2017) makes a white
// dielectric return exactly what the specular lobe does not, and keeps the same colours head-on.
//
// E_s is tabulated once per process (about 20 ms) over sqrt(F0) (16 steps, both sides of the interface),
// sqrt(mu) and roughness (32 steps each) with 128 stratified VNDF samples per entry shared by every eta, and
// interpolated trilinearly. A white rough dielectric then returns 1 within 1% at every angle (bsdf_test).

namespace dacrt {

/// E_s for a unit wo with wo.z = mu (clamped to [0, 1]), roughness in [0, 1] (alpha = roughness^2) and
/// eta = n_far / n_near. 0 for eta = 1; the exact Fresnel reflectance for a mirror (alpha below
/// Bsdf::kSmoothAlpha) is the caller's business.
float dielectric_specular_albedo(float mu, float roughness, float eta);

}  // namespace dacrt
