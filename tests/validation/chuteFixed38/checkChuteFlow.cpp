/*---------------------------------------------------------------------------*\
Description
    checkChuteFlow: validation checks of a demChuteFoam case from its frames.
    Bins the flowing grains by height above baseTop (1 d43 bins, volume
    weighted, all frames), then checks the paper's own terms (issue 16, item 5):
      - steady: the last `-steadyIntervals N` (default 2) intervals of
        postProcessing/demChuteFoam/flowStats.dat (0.25 s each in the
        tutorials; the last holds the recorded frames) agree pairwise, each
        with the one before: mean velocity and velocity std within 5 %, flow
        height within 10 % (paper §2.1/§2.3, after Arran et al. 2024),
      - negligible basal slip: the lowest bin's velocity below 5 % of the
        surface velocity (the highest bin within the flow height),
      - the mean velocity rises monotonically within the flow (allowing noise
        of 2 % of the maximum between neighbouring bins).
    The Bagnold fit v = A [h^{3/2} - (h - z)^{3/2}] and the bulk solid fraction
    (bins between 0.2 h and 0.7 h) are printed; asserted only when -minR2 or
    -solidFraction is given. With -faster CASE2, also that CASE2's velocity
    at the same height is higher (a steeper slope flows faster).

Usage
    checkChuteFlow CASE [-minR2 0.95] [-solidFraction 0.50 0.62] [-faster CASE2]
                   [-steadyIntervals N] [-skip steady|slip|monotonic]...
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/DatWriter.hpp"
#include "dem/SteadyStateDetector.hpp"
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

struct Profile
{
    double d43 = 0;
    std::vector<double> z, v, phi;   // bin centre above baseTop [m], velocity, solid fraction
    double height = 0;               // flow height: top of the bins with phi >= 0.25 phi_bulk
};

Profile profile(const fs::path& caseDir)
{
    const gf::Dictionary g = gf::Dictionary::read((caseDir / "dem" / "chuteGeometry").string());
    const double baseTop = g.lookup<double>("baseTop", "m");
    const double d43 = g.lookup<double>("flowD43", "m");
    const double area = g.lookup<double>("xLength", "m")
                      *(g.lookup<double>("yHigh", "m") - g.lookup<double>("yLow", "m"));
    const auto files = gf::listFrames(caseDir / "dem" / "frames");
    if (files.empty())
    {
        throw std::runtime_error("no frames in " + caseDir.string());
    }
    const int nBins = 40;
    std::vector<double> vol(nBins, 0), volV(nBins, 0);
    for (const auto& f : files)
    {
        const gf::Frame fr = gf::readFrame(f);
        for (std::size_t i = 0; i < fr.size(); ++i)
        {
            if (fr.type[i] != 1) continue;
            const int b = static_cast<int>(std::floor((fr.z[i] - baseTop)/d43));
            if (b < 0 || b >= nBins) continue;
            const double w = std::pow(double(fr.d[i]), 3)*M_PI/6;
            vol[b] += w;
            volV[b] += w*fr.vx[i];
        }
    }
    Profile p;
    p.d43 = d43;
    for (int b = 0; b < nBins; ++b)
    {
        p.z.push_back((b + 0.5)*d43);
        p.v.push_back(vol[b] > 0 ? volV[b]/vol[b] : 0.0);
        p.phi.push_back(vol[b]/(files.size()*area*d43));
    }
    double phiMax = 0;
    for (double f : p.phi) phiMax = std::max(phiMax, f);
    for (int b = 0; b < nBins; ++b)
    {
        if (p.phi[b] >= 0.25*phiMax) p.height = (b + 1)*d43;
    }
    return p;
}

// Best A for a given h, and R², over bins with z < h
double bagnoldR2(const Profile& p, double h, double* aOut)
{
    double sxy = 0, sxx = 0;
    std::vector<std::pair<double, double>> pts;
    for (std::size_t b = 0; b < p.z.size(); ++b)
    {
        if (p.z[b] >= h || p.phi[b] <= 0) continue;
        const double x = std::pow(h, 1.5) - std::pow(h - p.z[b], 1.5);
        pts.emplace_back(x, p.v[b]);
        sxy += x*p.v[b];
        sxx += x*x;
    }
    if (pts.size() < 4 || sxx <= 0) return -1;
    const double a = sxy/sxx;
    double mean = 0;
    for (auto& q : pts) mean += q.second;
    mean /= pts.size();
    double ssRes = 0, ssTot = 0;
    for (auto& q : pts)
    {
        ssRes += std::pow(q.second - a*q.first, 2);
        ssTot += std::pow(q.second - mean, 2);
    }
    if (aOut) *aOut = a;
    return ssTot > 0 ? 1 - ssRes/ssTot : -1;
}

//- The paper's steady criterion (gf::SteadyStateDetector with the paper's tolerances, no trend
//  check) on the last `n` intervals of the run's flowStats.dat
bool steady(const fs::path& caseDir, int n)
{
    const fs::path file = caseDir / "postProcessing" / "demChuteFoam" / "flowStats.dat";
    const gf::DatTable t = gf::DatTable::read(file);
    const auto time = t.column("time"), u = t.column("meanVelocity"), sd = t.column("velocityStd"),
               h = t.column("flowHeight");
    if (int(time.size()) < n || n < 2)
    {
        std::cout << "steady: " << time.size() << " intervals in " << file.string() << ", "
                  << n << " (at least 2) needed\n";
        return false;
    }
    gf::SteadyStateCriteria paper;          // 5 % velocity and std, 10 % height (§2.3)
    paper.intervals = n;
    paper.trendTolerance = HUGE_VAL;        // the paper has no trend check
    paper.stoppedVelocity = 0.0;
    gf::SteadyStateDetector detector(paper);
    for (std::size_t i = time.size() - std::size_t(n); i < time.size(); ++i)
    {
        detector.add({time[i], u[i], sd[i], h[i], 0.0});
    }
    std::cout << "steady (last " << n << " intervals): " << detector.report() << " -> "
              << (detector.steady() ? "agree" : "DIFFER") << '\n';
    return detector.steady();
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2)
    {
        std::cerr << "Usage: checkChuteFlow CASE [-minR2 R] [-solidFraction LO HI] [-faster CASE2]"
                     " [-steadyIntervals N] [-skip steady|slip|monotonic]...\n";
        return 2;
    }
    double minR2 = 0.95, phiLo = 0.50, phiHi = 0.62;
    bool checkBagnold = false, checkPhi = false;
    int steadyIntervals = 2;
    std::string faster;
    std::vector<std::string> skipped;
    auto checked = [&skipped](const std::string& name)
    {
        return std::find(skipped.begin(), skipped.end(), name) == skipped.end();
    };
    for (int i = 2; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "-minR2" && i + 1 < argc) { minR2 = std::atof(argv[++i]); checkBagnold = true; }
        else if (a == "-solidFraction" && i + 2 < argc)
        {
            phiLo = std::atof(argv[++i]);
            phiHi = std::atof(argv[++i]);
            checkPhi = true;
        }
        else if (a == "-steadyIntervals" && i + 1 < argc) steadyIntervals = std::atoi(argv[++i]);
        else if (a == "-faster" && i + 1 < argc) faster = argv[++i];
        else if (a == "-skip" && i + 1 < argc) skipped.push_back(argv[++i]);
        else { std::cerr << "checkChuteFlow: unknown option " << a << "\n"; return 2; }
    }
    try
    {
        const Profile p = profile(argv[1]);
        bool ok = true;
        std::cout << "# z/d43  v [m/s]  phi\n";
        for (std::size_t b = 0; b < p.z.size() && p.z[b] < p.height + 2*p.d43; ++b)
        {
            std::cout << p.z[b]/p.d43 << ' ' << p.v[b] << ' ' << p.phi[b] << '\n';
        }
        std::cout << "flow height " << p.height/p.d43 << " d43\n";
        // monotonic rise from ~0, within the flow
        double vMax = 0;
        for (std::size_t b = 0; b < p.z.size() && p.z[b] < p.height; ++b) vMax = std::max(vMax, p.v[b]);
        bool monotonic = true;
        for (std::size_t b = 1; b < p.z.size() && p.z[b] < p.height; ++b)
        {
            if (p.v[b] < p.v[b - 1] - 0.02*vMax) monotonic = false;
        }
        std::cout << "velocity: max " << vMax << " m/s, monotonic " << (monotonic ? "yes" : "no") << '\n';
        if (checked("monotonic") && (!monotonic || !(vMax > 0.05))) ok = false;
        // basal slip: the lowest bin against the surface velocity (the highest bin in the flow)
        double surface = 0;
        for (std::size_t b = 0; b < p.z.size() && p.z[b] < p.height; ++b) surface = p.v[b];
        const double slip = surface > 0 ? p.v[0]/surface : 1;
        std::cout << "basal slip: lowest bin " << p.v[0] << " m/s, " << 100*slip << " % of the surface"
                  << " velocity " << surface << " m/s (< 5 %)\n";
        if (checked("slip") && !(slip < 0.05)) ok = false;
        if (checked("steady") && !steady(argv[1], steadyIntervals)) ok = false;
        // Bagnold fit, h searched around the flow height
        double bestR2 = -1, bestH = 0, bestA = 0;
        for (double h = 0.6*p.height; h <= 1.4*p.height; h += 0.01*p.height)
        {
            double a = 0;
            const double r2 = bagnoldR2(p, h, &a);
            if (r2 > bestR2) { bestR2 = r2; bestH = h; bestA = a; }
        }
        std::cout << "Bagnold fit: h " << bestH/p.d43 << " d43, A " << bestA << ", R^2 " << bestR2
                  << (checkBagnold ? " (>= " + std::to_string(minR2) + ")" : " (reported)") << '\n';
        if (checkBagnold && !(bestR2 >= minR2)) ok = false;
        double phiSum = 0; int nPhi = 0;
        for (std::size_t b = 0; b < p.z.size(); ++b)
        {
            if (p.z[b] >= 0.2*p.height && p.z[b] <= 0.7*p.height) { phiSum += p.phi[b]; ++nPhi; }
        }
        const double phiBulk = nPhi ? phiSum/nPhi : 0;
        std::cout << "bulk solid fraction " << phiBulk;
        if (checkPhi) std::cout << " (in [" << phiLo << ", " << phiHi << "])";
        std::cout << (checkPhi ? "\n" : " (reported)\n");
        if (checkPhi && !(phiBulk >= phiLo && phiBulk <= phiHi)) ok = false;
        if (!faster.empty())
        {
            const Profile q = profile(faster);
            const double zRef = 0.5*std::min(p.height, q.height);
            const std::size_t b = static_cast<std::size_t>(zRef/p.d43);
            std::cout << "at z = " << p.z[b]/p.d43 << " d43: " << p.v[b] << " m/s here, " << q.v[b]
                      << " m/s in " << faster << '\n';
            if (!(q.v[b] > p.v[b])) ok = false;
        }
        std::cout << (ok ? "PASS" : "FAIL") << std::endl;
        return ok ? 0 : 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "checkChuteFlow: " << e.what() << std::endl;
        return 1;
    }
}
