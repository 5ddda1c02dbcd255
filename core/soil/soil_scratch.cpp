#include "core/soil/soil_scratch.hpp"

namespace mixsph {

void SoilScratch::resize(std::size_t n) {
    for (auto* c :
         {&vx, &vy, &sxx, &syy, &sxy, &szz, &Sxx, &Syy, &Sxy, &Lxx, &Lxy, &Lyx, &Lyy, &vol})
        assign_padded(*c, n, 0.0);
    assign_padded(rho, n, 1.0);
    for (auto& c : smooth)
        assign_padded(c, n, 0.0);
    for (auto* c : {&xf, &yf, &mf, &rhof, &rho_devf, &volf, &vxf, &vyf, &Sxxf, &Syyf, &Sxyf})
        assign_padded(*c, n, 0.0f);
}

void WallSoilScratch::resize(std::size_t n) {
    for (auto* c : {&mass, &vol, &sxx, &syy, &sxy, &szz, &Sxx, &Syy, &Sxy, &vx, &vy, &zero,
                    &floor_tangential, &floor_normal})
        assign_padded(*c, n, 0.0);
    assign_padded(rho, n, 1.0);
}

} // namespace mixsph
