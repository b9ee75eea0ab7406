/*---------------------------------------------------------------------------*\
Description
    gf::ParticleSizeDistribution: a particle size histogram (diameter bin edges
    and the volume fraction of each bin), its moment diameters d43 and d32, and
    sampling of particle diameters from it.

    Within a bin the number of particles is taken uniform in ln d; the
    histogram's moments and the sampler use that same assumption, so a large
    sample reproduces the histogram's d43 and d32.

    Defaults (DESIGN.md §6): a log-normal by number in ln d truncated at ±3σ,
    with μ and σ adjusted so that the truncated histogram keeps the stated d43
    and d32 (d43/d32 = exp(σ²) before truncation).

    Dictionary forms (inside granularProperties or chuteProperties/substrate):

        psd { type logNormal; d43 875.4 [um]; d32 814.7 [um]; truncation 3; bins 24; }
        psd { type histogram; diameters (0.5 0.6 0.8 1.0 1.2) [mm];
              volumeFractions (0.1 0.3 0.4 0.2); }

    Property        | Description                            | Required | Default | Units
    type            | logNormal or histogram                 | yes      |         |
    d43, d32        | moment diameters (logNormal)           | yes      |         | length
    truncation      | truncation in σ (logNormal)            | no       | 3       |
    bins            | number of bins (logNormal)             | no       | 24      |
    diameters       | bin edges, increasing (histogram)      | yes      |         | length
    volumeFractions | one per bin, summing to 1 (histogram)  | yes      |         |

Usage
    auto psd = gf::ParticleSizeDistribution::fromDict(dict.subDict("psd"));
    std::mt19937_64 rng(seed);
    std::vector<double> d = psd.sample(2500, rng);
    double d43 = psd.d43(), sampled = gf::ParticleSizeDistribution::sampleD43(d);
\*---------------------------------------------------------------------------*/
#pragma once

#include <random>
#include <vector>

namespace gf
{

class Dictionary;

class ParticleSizeDistribution
{
public:
    //- Bin edges [m] (n+1, increasing, > 0) and volume fractions (n, >= 0, sum 1 within 1e-3)
    ParticleSizeDistribution(std::vector<double> edges, std::vector<double> volumeFractions);

    //- Truncated log-normal by number whose histogram has the given d43 and d32
    static ParticleSizeDistribution logNormal
    (
        double d43, double d32, double truncationSigma = 3.0, int bins = 24
    );

    //- The paper's flow sand (d43 875.4 µm, d32 814.7 µm) and base sand (1063.5, 983.0 µm)
    static ParticleSizeDistribution paperFlowSand();
    static ParticleSizeDistribution paperBaseSand();

    //- From a `psd` dictionary (see the header); errors name the file and keyword
    static ParticleSizeDistribution fromDict(const Dictionary& dict);

    const std::vector<double>& edges() const { return edges_; }
    const std::vector<double>& volumeFractions() const { return volumeFractions_; }
    double minDiameter() const { return edges_.front(); }
    double maxDiameter() const { return edges_.back(); }

    //- Moment diameters of the histogram
    double d43() const;
    double d32() const;
    //- Mean particle volume [m^3] (number-weighted)
    double meanVolume() const;

    //- One diameter [m]
    double sample(std::mt19937_64& rng) const;
    std::vector<double> sample(std::size_t n, std::mt19937_64& rng) const;

    static double sampleD43(const std::vector<double>& diameters);
    static double sampleD32(const std::vector<double>& diameters);

private:
    //- <d^k> within bin i for a number density uniform in ln d
    double binMoment(std::size_t i, int k) const;
    //- Number fraction of each bin
    std::vector<double> numberFractions() const;
    double moment(int k) const;

    std::vector<double> edges_;
    std::vector<double> volumeFractions_;
    std::vector<double> cumulativeNumber_;
};

} // namespace gf
