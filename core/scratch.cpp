#include "core/scratch.hpp"

namespace mixsph {

namespace {
void fit(RealColumn& c, std::size_t n, double pad) {
    c.assign(n + kLanes, pad);
}
void fit(FloatColumn& c, std::size_t n) {
    c.assign(n + kLanes, 0.0f);
}
} // namespace

void WaterScratch::resize(std::size_t n) {
    for (auto* c : {&vx, &vy, &p, &txx_next, &txy_next, &tyy_next, &p_rho, &inv_rho, &phi_rho2,
                    &vol, &rho_dev, &Gx_next, &Gy_next})
        fit(*c, n, 0.0);
    for (auto* c : {&rho, &rho_t, &phi})
        fit(*c, n, 1.0);
    for (auto* c : {&xf, &yf, &volf, &vxf, &vyf, &mf, &rhof, &rho_devf, &p_rhof, &inv_rhof,
                    &phi_rho2f, &txxf, &txyf, &tyyf, &phif, &Gxf, &Gyf})
        fit(*c, n);
}

void DragScratch::resize(std::size_t n) {
    for (auto* c : {&weight, &lambda, &decay, &share})
        fit(*c, n, 0.0);
}

void PairScratch::resize(std::size_t pairs, PairPrecision precision) {
    const auto sized = [pairs](auto& f) {
        for (auto* c : {&f.relax, &f.lead, &f.term})
            c->resize(pairs);
    };
    precision == PairPrecision::Single ? sized(single_) : sized(double_);
    jx.resize(pairs), jy.resize(pairs);
}

void WallScratch::resize(std::size_t n) {
    for (auto* c :
         {&p, &vx, &vy, &zero, &txx, &txy, &tyy, &p_rho, &inv_rho, &phi_rho2, &vol, &mass})
        fit(*c, n, 0.0);
    for (auto* c : {&rho, &phi})
        fit(*c, n, 1.0);
    for (auto* c : {&xf, &yf, &volf, &vxf, &vyf})
        fit(*c, n);
    wet.assign(n, 1);
}

void SoilScratch::resize(std::size_t n) {
    for (auto* c : {&vx, &vy, &sxx, &syy, &sxy, &szz, &Sxx, &Syy, &Sxy, &Lxx, &Lxy, &Lyx, &Lyy,
                    &vol, &gpx, &gpy})
        fit(*c, n, 0.0);
    fit(rho, n, 1.0);
    for (auto& c : smooth)
        fit(c, n, 0.0);
    for (auto* c : {&xf, &yf, &mf, &rhof, &rho_devf, &volf, &vxf, &vyf, &Sxxf, &Syyf, &Sxyf})
        fit(*c, n);
}

void WallSoilScratch::resize(std::size_t n) {
    for (auto* c : {&mass, &vol, &sxx, &syy, &sxy, &szz, &Sxx, &Syy, &Sxy, &vx, &vy, &zero})
        fit(*c, n, 0.0);
    fit(rho, n, 1.0);
}

} // namespace mixsph
