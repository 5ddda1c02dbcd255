#include "core/water/water_scratch.hpp"

namespace mixsph {

void WaterScratch::resize(std::size_t n) {
    for (auto* c : {&vx, &vy, &p, &txx_next, &txy_next, &tyy_next, &p_rho, &inv_rho, &phi_rho2,
                    &vol, &rho_dev, &Gx_next, &Gy_next})
        assign_padded(*c, n, 0.0);
    for (auto* c : {&rho, &rho_t, &phi})
        assign_padded(*c, n, 1.0);
    for (auto* c : {&xf, &yf, &volf, &vxf, &vyf, &mf, &rhof, &rho_devf, &p_rhof, &inv_rhof,
                    &phi_rho2f, &txxf, &txyf, &tyyf, &phif, &Gxf, &Gyf})
        assign_padded(*c, n, 0.0f);
}

void WallScratch::resize(std::size_t n) {
    for (auto* c :
         {&p, &vx, &vy, &zero, &txx, &txy, &tyy, &p_rho, &inv_rho, &phi_rho2, &vol, &mass})
        assign_padded(*c, n, 0.0);
    for (auto* c : {&rho, &phi})
        assign_padded(*c, n, 1.0);
    for (auto* c : {&xf, &yf, &volf, &vxf, &vyf})
        assign_padded(*c, n, 0.0f);
    wet.assign(n, 1);
}

} // namespace mixsph
