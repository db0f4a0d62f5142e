// Particle diameters for the pour, drawn with the pour's seeded stream. The size laws within a
// class are the granulation library's (number- and mass-log-uniform), so that `granulate` and
// `pack` spread sizes with the same code.
#pragma once
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace sinterbed::dem {

using Rng = std::mt19937_64;

class SizeSampler {
public:
    virtual ~SizeSampler() = default;
    virtual double sampleDiameter(Rng& rng) const = 0;
    virtual double minDiameter() const = 0;
    virtual double maxDiameter() const = 0;
    /// Number-mean of d^3 (so that mean particle volume = pi/6 * meanCube).
    virtual double meanCube() const = 0;
    /// Number-mean of d^2 (mean particle surface = pi * meanSquare).
    virtual double meanSquare() const = 0;
};

class MonodisperseSampler final : public SizeSampler {
public:
    explicit MonodisperseSampler(double d) : d_(d) {}
    double sampleDiameter(Rng&) const override { return d_; }
    double minDiameter() const override { return d_; }
    double maxDiameter() const override { return d_; }
    double meanCube() const override { return d_ * d_ * d_; }
    double meanSquare() const override { return d_ * d_; }

private:
    double d_;
};

/// Sieve table: mass fraction per size class [lower, upper]. Within a class
/// the diameter is log-uniform by number. A class is picked with probability
/// proportional to (mass fraction / mean particle mass of the class), so the
/// sampled mass distribution reproduces the table.
class SieveSampler final : public SizeSampler {
public:
    struct SizeClass {
        double lower, upper, massFraction;
    };
    /// How sizes spread inside a class. NumberLogUniform: number density ~ 1/d.
    /// MassLogUniform: mass density ~ 1/d (number ~ d^-4), the granulation library's
    /// default "log-uniform" law, which puts more particles near the lower bound.
    enum class WithinClass { NumberLogUniform, MassLogUniform };
    explicit SieveSampler(std::vector<SizeClass> classes, WithinClass law = WithinClass::NumberLogUniform);
    double sampleDiameter(Rng& rng) const override;
    double minDiameter() const override;
    double maxDiameter() const override;
    double meanCube() const override;
    double meanSquare() const override;

private:
    /// E[d^3] and E[d^2] by number within one class, from the law's mass means of d^-3 and d^-1.
    double classMeanCube(const SizeClass& c) const;
    double classMeanSquare(const SizeClass& c) const;
    /// The number-mean over the classes of a per-class number-mean.
    double numberMean(double (SieveSampler::*classMean)(const SizeClass&) const) const;
    std::vector<SizeClass> classes_;
    WithinClass law_;
    std::vector<double> cumulative_; // number probability, cumulative
};

} // namespace sinterbed::dem
