#include "sinterbed/dem/particles.hpp"
#include "vector_reuse.hpp"

namespace sinterbed::dem {

std::size_t ParticleStore::add(std::uint32_t pid, std::uint16_t mat, double r, double m, double inertia,
                               const Vec3& pos, const Vec3& vel, double liq)
{
    id.push_back(pid);
    material.push_back(mat);
    radius.push_back(r);
    mass.push_back(m);
    invMass.push_back(m > 0 ? 1.0 / m : 0.0);
    invInertia.push_back(inertia > 0 ? 1.0 / inertia : 0.0);
    liquid.push_back(liq);
    x.push_back(pos);
    v.push_back(vel);
    w.push_back(Vec3::Zero());
    f.push_back(Vec3::Zero());
    t.push_back(Vec3::Zero());
    xAtBuild.push_back(pos);
    if (!fExt.empty()) fExt.push_back(Vec3::Zero());
    if (oriented()) {
        orientation.push_back(Eigen::Quaterniond::Identity());
        principalInertia.push_back(Vec3::Constant(inertia));
        scale.push_back(2.0 * r);
    }
    return id.size() - 1;
}

namespace {
// Orphaned work-sharing: inside a parallel region the team shares the copy
// (the single's barrier orders each swap before the next array's reads);
// called outside one, it runs on the calling thread alone. tmp is sized
// beforehand (nothing may throw inside a parallel region), and after each swap
// it holds an array of the old size, at least the new one.
template <class T>
void permuteOne(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp)
{
#pragma omp single
    tmp.resize(order.size());
    const std::size_t n = order.size();
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) tmp[k] = a[order[k]];
#pragma omp single
    a.swap(tmp);
}
} // namespace

void ParticleStore::permute(const std::vector<std::uint32_t>& order)
{
    PermuteScratch scratch;
    permute(order, scratch);
}

void ParticleStore::permute(const std::vector<std::uint32_t>& order, PermuteScratch& s, int threads)
{
    detail::resizeReusing(s.u32, order.size());
    detail::resizeReusing(s.u16, order.size());
    detail::resizeReusing(s.f64, order.size());
    detail::resizeReusing(s.vec, order.size());
    if (oriented()) detail::resizeReusing(s.quat, order.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        permuteOne(id, order, s.u32);
        permuteOne(material, order, s.u16);
        for (auto* a : {&radius, &mass, &invMass, &invInertia, &liquid}) permuteOne(*a, order, s.f64);
        for (auto* a : {&x, &v, &w, &f, &t, &xAtBuild}) permuteOne(*a, order, s.vec);
        if (!fExt.empty()) permuteOne(fExt, order, s.vec);
        if (oriented()) {
            permuteOne(orientation, order, s.quat);
            permuteOne(principalInertia, order, s.vec);
            permuteOne(scale, order, s.f64);
        }
    }
}

std::vector<double> ParticleStore::equalVolumeRadii() const
{
    if (!oriented()) return radius;
    std::vector<double> r(size());
    for (std::size_t i = 0; i < size(); ++i) r[i] = 0.5 * scale[i];
    return r;
}

std::vector<double> ParticleStore::orientationComponents() const
{
    std::vector<double> q;
    q.reserve(4 * orientation.size());
    for (const auto& o : orientation) q.insert(q.end(), {o.w(), o.x(), o.y(), o.z()});
    return q;
}

void ParticleStore::reserve(std::size_t n)
{
    id.reserve(n);
    material.reserve(n);
    for (auto* a : {&radius, &mass, &invMass, &invInertia, &liquid}) a->reserve(n);
    for (auto* a : {&x, &v, &w, &f, &t, &xAtBuild}) a->reserve(n);
}

} // namespace sinterbed::dem
