#include "core/coupling/coupling_scratch.hpp"

namespace mixsph {

void DragScratch::resize(std::size_t n) {
    for (auto* c : {&weight, &lambda, &decay, &share})
        assign_padded(*c, n, 0.0);
}

void PairScratch::resize(std::size_t pairs, PairPrecision precision) {
    const auto sized = [pairs](auto& f) {
        for (auto* c : {&f.relax, &f.lead, &f.term})
            c->resize(pairs);
    };
    precision == PairPrecision::Single ? sized(single_) : sized(double_);
    jx.resize(pairs), jy.resize(pairs);
}

} // namespace mixsph
