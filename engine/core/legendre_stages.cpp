#include "core/legendre_stages.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace amoeba {

int legendre_stage_count(double dt_over_explicit) {
  // s^2 + s - 2 >= 4 dt / dt_explicit.
  const double s = std::ceil(std::sqrt(4.0 * std::max(dt_over_explicit, 0.0) + 2.25) - 0.5);
  return std::max(2, static_cast<int>(s));
}

void set_legendre_stages(LegendreStages& st, int s) {
  if (s < 2) throw std::invalid_argument("legendre_stages: at least 2 stages");
  const auto n = static_cast<std::size_t>(s) + 1;
  st.s = s;
  for (auto* v : {&st.mu, &st.nu, &st.mu_tilde, &st.gamma_tilde}) v->assign(n, 0.0);
  // b_j = (j^2 + j - 2) / (2 j (j + 1)) makes the stage polynomials Legendre's; b_0 = b_1 = b_2.
  auto b = [](int j) { return j < 2 ? 1.0 / 3.0 : (j * j + j - 2.0) / (2.0 * j * (j + 1.0)); };
  const double w1 = 4.0 / (s * s + s - 2.0);
  st.mu_tilde[1] = b(1) * w1;
  for (int j = 2; j <= s; ++j) {
    const auto k = static_cast<std::size_t>(j);
    st.mu[k] = (2.0 * j - 1.0) / j * b(j) / b(j - 1);
    st.nu[k] = -(j - 1.0) / j * b(j) / b(j - 2);
    st.mu_tilde[k] = st.mu[k] * w1;
    st.gamma_tilde[k] = -(1.0 - b(j - 1)) * st.mu_tilde[k];
  }
}

LegendreStages legendre_stages(int s) {
  LegendreStages st;
  set_legendre_stages(st, s);
  return st;
}

}  // namespace amoeba
