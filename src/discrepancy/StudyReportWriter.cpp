/*---------------------------------------------------------------------------*\
Description
    gf::StudyReportWriter (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/StudyReportWriter.hpp"

#include "caseTree/DatWriter.hpp"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace gf
{

namespace
{

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') { out += "\\n"; continue; }
        out += c;
    }
    return out + "\"";
}

std::string number(double x)
{
    if (!std::isfinite(x)) return "null";
    std::ostringstream s;
    s << std::setprecision(8) << x;
    return s.str();
}

//- {"name": value, ...}
std::string object(const std::map<std::string, double>& values)
{
    std::string out = "{";
    for (const auto& [name, value] : values)
    {
        out += (out.size() > 1 ? ", " : "") + quoted(name) + ": " + number(value);
    }
    return out + "}";
}

} // namespace


StudyReportWriter::StudyReportWriter
(
    const ObservableLayout& layout, const StudyReport& report, ReportContext context
)
:
    layout_(layout), report_(report), context_(std::move(context))
{}


namespace
{

void verdictSection(std::ostream& m, const StudyReport& r)
{
    m << "## Verdict\n\n**" << r.verdict.kind;
    auto set = [&r]()
    {
        std::string names;
        for (const SelectedEffect& e : r.effects) names += (names.empty() ? "" : " + ") + e.name;
        return names;
    };
    if (r.verdict.kind == "named" || r.verdict.kind == "partly") m << ": " << set();
    if (r.verdict.kind == "ambiguous")
    {
        m << ": " << r.verdict.effect << " or " << r.verdict.alternative
          << (r.verdict.lookAlike ? " (not a candidate)" : "");
    }
    m << "**\n\n" << r.verdict.message << "\n\n";
    for (const std::string& note : r.boundNotes) m << "- " << note << "\n";
    if (!r.boundNotes.empty()) m << "\n";

}

//- What differs before any run, and the designed further experiments
void casesSection(std::ostream& m, const ReportContext& c)
{
    if (!c.aPrioriMismatches.empty())
    {
        m << "## Before any run: the cases differ in what both state\n\n";
        for (const std::string& x : c.aPrioriMismatches) m << "- " << x << "\n";
        m << "\nA gap from these is no missing effect: make the model case match first.\n\n";
    }
    if (!c.experiments.empty())
    {
        m << "## Experiments\n\nThe gap stacks the measured case and " << c.experiments.size()
          << " further experiment(s), each compared with the model case run under its conditions"
             " (its observables are named <experiment>/<observable> below):\n\n";
        for (const std::string& x : c.experiments) m << "- " << x << "\n";
        m << "\n";
    }
}

void detectionSection(std::ostream& m, const StudyReport& r, const ReportContext& c, const std::string& along)
{
    m << "## Detection\n\n| test | statistic | dof | p |\n| --- | --- | --- | --- |\n";
    m << "| omnibus χ² (after re-tuning) | " << r.omnibus << " | " << r.omnibusDof << " | "
      << r.verdict.omnibusP << " |\n";
    m << "| structure along " << along << " | " << r.structure << " | " << r.structureDof << " | "
      << r.verdict.structureP << " |\n";
    m << "| omnibus χ² with the selected effects | | | " << r.omnibusPAfter << " |\n";
    m << "| structure with the selected effects | | | " << r.structurePAfter << " |\n\n";
    m << "Significance α = " << c.significance << " (α/2 per detection test, α/K per candidate).";
    m << " Noise: " << c.noiseModel << " of the measured case";
    if (c.modelNoise > 0.0)
    {
        m << ", plus the model's own sampling noise, " << c.modelNoise
          << " × the measured mean's (the gap's noise is " << 1.0 + c.modelNoise << " Σ)";
        if (c.modelSeeds > 1)
        {
            m << "; the model is the mean of " << c.modelSeeds << " runs with different seeds"
                 " at every trial (modelNoise divided by " << c.modelSeeds << ")";
        }
    }
    m << ".\n\n";

}

void candidatesSection(std::ostream& m, const StudyReport& r)
{
    m << "## Candidates\n\n| effect | Δχ² | p | share of structured gap | fitted size | detectable size | eligible | note |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const CandidateScore& c : r.candidates)
    {
        if (!c.expressible)
        {
            m << "| " << c.name << " | | | | | | | " << c.note << " |\n";
            continue;
        }
        m << "| " << c.name << " | " << c.deltaChi2 << " | " << c.pValue << " | "
          << 100.0*c.share << " % | " << c.size << " | " << c.detectableSize << " | "
          << (c.eligible ? "yes" : "no") << " | " << c.note << " |\n";
    }
    for (std::size_t k = 1; k < r.steps.size(); ++k)
    {
        m << "\nSelection step " << k + 1 << " (with " << k << " effect(s) fitted):\n\n"
          << "| effect | Δχ² | p | share | fitted size | eligible | note |\n| --- | --- | --- | --- | --- | --- | --- |\n";
        for (const CandidateScore& c : r.steps[k])
        {
            m << "| " << c.name << " | " << c.deltaChi2 << " | " << c.pValue << " | " << 100.0*c.share
              << " % | " << c.size << " | " << (c.eligible ? "yes" : "no") << " | " << c.note << " |\n";
        }
    }
}

void calibrationSection(std::ostream& m, const StudyReport& r, const ReportContext& c)
{
    m << "\n## Re-tuned baseline\n\n";
    for (const auto& [k, v] : r.retuned) m << "- `" << k << "` = " << v << "\n";
    if (!r.effects.empty())
    {
        m << "\n## Calibration (joint fit of the selected set)\n\n";
        for (const SelectedEffect& e : r.effects)
        {
            m << "- `" << e.key << "` (" << e.name << "): fitted size " << e.fit.size
              << " (95 % interval " << e.fit.lower << " to " << e.fit.upper << ", "
              << e.fit.evaluations << " trial sizes)\n";
        }
        if (r.verdict.kind == "named")
        {
            m << "\nCalibrated model case: `" << c.calibratedCase << "` with\n\n";
        }
        else
        {
            m << "\nNot written as a calibrated case (the verdict is " << r.verdict.kind << "); the fit:\n\n";
        }
        for (const auto& [k, v] : r.calibratedBaseline) m << "- `" << k << "` = " << v << "\n";
    }
}

void gapsSection(std::ostream& m, const StudyReport& r, const std::string& along)
{
    m << "\n## Gap per observable (whitened χ²) and the confirmation gate\n\n"
      << "| observable | entries | model case | re-tuned | with effect(s) | p after | structure p after | gate |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const ObservableGap& g : r.gaps)
    {
        m << "| " << g.name << (g.heldOut ? " (held out)" : "") << " | " << g.entries << " | "
          << g.original << " | " << g.before << " | " << g.after << " | " << g.pAfter << " | "
          << (g.heldOut ? std::string("") : [&g] { std::ostringstream x; x << g.structurePAfter; return x.str(); }())
          << " | " << (g.passed ? "passed" : "failed") << " |\n";
    }
    m << "| all | | | " << r.chi2Before << " | " << r.chi2After << " |\n\n";
    m << "Structured gap (smooth part along " << along << "): " << r.structureBefore << " before, "
      << r.structureAfter << " after.\n\n";
}

void runsSection(std::ostream& m, const StudyReport& r, const ReportContext& c)
{
    if (c.inProcess)
    {
        m << "## Runs\n\n" << r.runs << " model evaluations in-process (gf::BulkingModel or gf::ContinuumModel, no case"
          << " copies), budget " << c.runBudget << ".\n";
    }
    else
    {
        m << "## Runs\n\n" << r.runs << " model runs (" << c.reusedRuns
          << " reused from earlier studies), budget " << c.runBudget << ".\n";
    }
}

} // namespace


std::string StudyReportWriter::markdown() const
{
    const StudyReport& r = report_;
    std::ostringstream m;
    m << std::setprecision(4);
    m << "# findMissingEffect report\n\n";
    m << "- measured case: `" << context_.measuredCase << "`\n";
    m << "- model case: `" << context_.modelCase << "`\n";
    m << "- command: `" << context_.command << "`\n\n";
    verdictSection(m, r);
    casesSection(m, context_);
    const std::string along = layout_.has("boundaryTrace") ? "time" : "depth";
    detectionSection(m, r, context_, along);
    candidatesSection(m, r);
    calibrationSection(m, r, context_);
    gapsSection(m, r, along);
    runsSection(m, r, context_);
    return m.str();
}


std::string StudyReportWriter::json() const
{
    const StudyReport& r = report_;
    std::ostringstream j;
    j << "{\n  \"verdict\": {\"kind\": " << quoted(r.verdict.kind)
      << ", \"effect\": " << quoted(r.verdict.effect)
      << ", \"alternative\": " << quoted(r.verdict.alternative)
      << ", \"lookAlike\": " << (r.verdict.lookAlike ? "true" : "false")
      << ", \"separatingObservable\": " << quoted(r.verdict.separatingObservable)
      << ", \"changesAlone\": " << quoted(r.verdict.changesAlone)
      << ", \"message\": " << quoted(r.verdict.message) << ", \"effects\": [";
    for (std::size_t i = 0; i < r.effects.size(); ++i)
    {
        const SelectedEffect& e = r.effects[i];
        j << (i ? ", " : "") << "{\"name\": " << quoted(e.name) << ", \"key\": " << quoted(e.key)
          << ", \"size\": " << number(e.fit.size) << ", \"lower\": " << number(e.fit.lower)
          << ", \"upper\": " << number(e.fit.upper) << "}";
    }
    j << "], \"notes\": [";
    for (std::size_t i = 0; i < r.boundNotes.size(); ++i) j << (i ? ", " : "") << quoted(r.boundNotes[i]);
    j << "]},\n";
    j << "  \"detection\": {\"omnibus\": " << number(r.omnibus) << ", \"omnibusDof\": " << r.omnibusDof
      << ", \"omnibusP\": " << number(r.verdict.omnibusP) << ", \"structure\": " << number(r.structure)
      << ", \"structureDof\": " << r.structureDof << ", \"structureP\": " << number(r.verdict.structureP)
      << ", \"detected\": " << (r.verdict.detected ? "true" : "false")
      << ", \"omnibusPAfter\": " << number(r.omnibusPAfter) << ", \"structurePAfter\": "
      << number(r.structurePAfter) << "},\n";
    j << "  \"candidates\": [";
    for (std::size_t i = 0; i < r.candidates.size(); ++i)
    {
        const CandidateScore& c = r.candidates[i];
        j << (i ? ",\n    " : "\n    ") << "{\"name\": " << quoted(c.name)
          << ", \"expressible\": " << (c.expressible ? "true" : "false");
        if (c.expressible)
        {
            j << ", \"key\": " << quoted(c.key) << ", \"deltaChi2\": " << number(c.deltaChi2)
              << ", \"p\": " << number(c.pValue) << ", \"share\": " << number(c.share)
              << ", \"size\": " << number(c.size) << ", \"detectableSize\": " << number(c.detectableSize)
              << ", \"eligible\": " << (c.eligible ? "true" : "false");
        }
        j << ", \"note\": " << quoted(c.note) << "}";
    }
    j << "\n  ],\n  \"experiments\": [";
    for (std::size_t i = 0; i < context_.experiments.size(); ++i) j << (i ? ", " : "") << quoted(context_.experiments[i]);
    j << "], \"modelSeeds\": " << context_.modelSeeds << ",\n  \"noiseCorrelation\": "
      << object(r.noise.correlation) << ",\n  \"retuned\": " << object(r.retuned) << ",\n  \"fit\": ";
    if (r.verdict.kind == "named")
    {
        j << "{\"key\": " << quoted(r.fittedKey) << ", \"size\": " << number(r.fit.size)
          << ", \"lower\": " << number(r.fit.lower) << ", \"upper\": " << number(r.fit.upper)
          << ", \"calibratedCase\": " << quoted(context_.calibratedCase) << "}";
    }
    else
    {
        j << "null";
    }
    j << ",\n  \"gaps\": [";
    for (std::size_t i = 0; i < r.gaps.size(); ++i)
    {
        const ObservableGap& g = r.gaps[i];
        j << (i ? ", " : "") << "{\"observable\": " << quoted(g.name) << ", \"entries\": " << g.entries
          << ", \"original\": " << number(g.original) << ", \"before\": " << number(g.before)
          << ", \"after\": " << number(g.after) << ", \"heldOut\": " << (g.heldOut ? "true" : "false")
          << ", \"pAfter\": " << number(g.pAfter) << ", \"structurePAfter\": " << number(g.structurePAfter)
          << ", \"passed\": " << (g.passed ? "true" : "false") << "}";
    }
    j << "],\n  \"structuredGap\": {\"before\": " << number(r.structureBefore) << ", \"after\": "
      << number(r.structureAfter) << "},\n";
    j << "  \"runs\": " << r.runs << ", \"reusedRuns\": " << context_.reusedRuns
      << ", \"runBudget\": " << context_.runBudget << "\n}\n";
    return j.str();
}


void StudyReportWriter::write(const fs::path& folder) const
{
    fs::create_directories(folder);
    atomicWriteText(folder / "report.md", markdown());
    atomicWriteText(folder / "report.json", json());
    if (report_.measured.size() == 0) return;

    // gnuplot script beside the data (restyle and rerun: gnuplot plots.gp)
    std::ostringstream gp;
    gp << "# findMissingEffect plots: gnuplot plots.gp\n"
       << "set terminal pngcairo size 1200,500\nset key top left\nset grid\n";
    writeProfiles(folder, gp);
    writeTrace(folder, gp);
    writeScores(folder, gp);
    atomicWriteText(folder / "plots.gp", gp.str());
}


void StudyReportWriter::writeProfiles(const fs::path& folder, std::ostream& gp) const
{
    // measured against the model, per depth bin: profiles.dat, and profiles.<name>.dat for
    // each further experiment (its own bins)
    for (std::size_t x = 0; x < layout_.experiments(); ++x)
    {
        const std::string experiment = layout_.experimentName(x);
        const std::vector<double>& binZ = layout_.experiment(x).binZ();
        std::vector<DatColumn> columns = {{"z", "m"}};
        std::vector<const ObservableBlock*> profiles;
        for (const ObservableBlock& b : layout_.blocks())
        {
            if (b.experiment != x || !b.profile || b.observable == "boundaryTrace"
             || b.observable == "crossSlope") continue;
            profiles.push_back(&b);
            addEntryColumns(columns, b.observable, b.observable == "velocity" ? "m/s" : "m^2/s^2");
        }
        if (profiles.empty()) continue;
        const std::string file = x == 0 ? "profiles.dat" : "profiles." + experiment + ".dat";
        DatTable table(columns);
        table.addComment("findMissingEffect: measured and model profiles (Sigma: noise of the measurement)"
                         + (x == 0 ? std::string() : ", experiment " + experiment));
        for (std::size_t k = 0; k < binZ.size(); ++k)
        {
            std::vector<double> row = {binZ[k]};
            for (const ObservableBlock* b : profiles) addEntry(row, Eigen::Index(b->begin + k));
            table.addRow(row);
        }
        table.write(folder / file);

        for (std::size_t p = 0; p < profiles.size(); ++p)
        {
            const int c0 = 2 + int(p)*columnsPerEntry;
            const std::string& name = profiles[p]->observable;
            const std::string plot = x == 0 ? name : experiment + "." + name;
            const std::string units = name == "velocity" ? "u [m/s]" : "T [m^2/s^2]";
            gp << "set output '" << plot << ".png'\nset multiplot layout 1,2 title '" << profiles[p]->name << "'\n"
               << "set xlabel '" << units << "'\nset ylabel 'z [m]'\n"
               << "plot '" << file << "' u " << c0 << ":1:" << c0 + 4 << " w xerrorbars t 'measured', "
               << "'' u " << c0 + 1 << ":1 w l dt 3 t 'model case', "
               << "'' u " << c0 + 2 << ":1 w l t 're-tuned', "
               << "'' u " << c0 + 3 << ":1 w l lw 2 t 'with effect'\n"
               << "set xlabel 'whitened residual (measured - model)/sigma'\n"
               << "plot '" << file << "' u " << c0 + 5 << ":1 w lp t 'before', '' u " << c0 + 6
               << ":1 w lp t 'after', 0 w l lc 'black' notitle\n"
               << "unset multiplot\n";
        }
    }
}


void StudyReportWriter::writeTrace(const fs::path& folder, std::ostream& gp) const
{
    // measured against the model, per trace time (erosion depth, in mm in the plot)
    if (!layout_.has("boundaryTrace")) return;
    const ObservableBlock& b = layout_.block("boundaryTrace");
    std::vector<DatColumn> columns = {{"time", "s"}};
    addEntryColumns(columns, "erosionDepth", "m");
    DatTable table(columns);
    table.addComment("findMissingEffect: measured and model boundary trace, erosion depth against time"
                     " (Sigma: noise of the measurement)");
    for (std::size_t k = 0; k < b.size; ++k)
    {
        std::vector<double> row = {layout_.traceTime()[k]};
        addEntry(row, Eigen::Index(b.begin + k));
        table.addRow(row);
    }
    table.write(folder / "trace.dat");

    gp << "set output 'boundaryTrace.png'\nset multiplot layout 1,2 title 'boundary trace'\n"
       << "set xlabel 'time [s]'\nset ylabel 'erosion depth [mm]'\n"
       << "plot 'trace.dat' u 1:($2*1e3):($6*1e3) w yerrorbars pt 7 ps 0.4 t 'measured', "
       << "'' u 1:($3*1e3) w l dt 3 t 'model case', '' u 1:($4*1e3) w l t 're-tuned', "
       << "'' u 1:($5*1e3) w l lw 2 t 'with effect'\n"
       << "set ylabel 'whitened residual (measured - model)/sigma'\n"
       << "plot 'trace.dat' u 1:7 w lp pt 7 ps 0.4 t 'before', '' u 1:8 w lp pt 7 ps 0.4 t 'after',"
       << " 0 w l lc 'black' notitle\n"
       << "unset multiplot\n";
}


void StudyReportWriter::writeScores(const fs::path& folder, std::ostream& gp) const
{
    DatTable scores({{"index", ""}, {"deltaChi2", ""}, {"share", ""}, {"pValue", ""}});
    scores.addComment("findMissingEffect: candidate scores, in the order of plots.gp's labels");
    std::ostringstream labels;
    int index = 0;
    for (const CandidateScore& c : report_.candidates)
    {
        if (!c.expressible) continue;
        scores.addRow({double(index), c.deltaChi2, c.share, c.pValue});
        labels << (index ? ", " : "") << "\"" << c.name << "\" " << index;
        ++index;
    }
    scores.write(folder / "scores.dat");
    if (index == 0) return;
    gp << "set output 'scores.png'\nset terminal pngcairo size 800,500\nset style fill solid 0.6\n"
       << "set boxwidth 0.6\nset xtics (" << labels.str() << ")\nset xrange [-0.5:" << index - 0.5 << "]\n"
       << "set ylabel 'share of the structured gap explained'\nset yrange [0:1.05]\nunset xlabel\n"
       << "plot 'scores.dat' u 1:3 w boxes t 'share', 0.5 w l dt 2 t 'naming threshold'\n";
}


void StudyReportWriter::addEntryColumns
(
    std::vector<DatColumn>& columns, const std::string& name, const std::string& units
)
{
    for (const char* what : {"Measured", "ModelCase", "Retuned", "WithEffect", "Sigma"})
    {
        columns.push_back({name + what, units});
    }
    columns.push_back({name + "ResidualBefore", ""});
    columns.push_back({name + "ResidualAfter", ""});
}


void StudyReportWriter::addEntry(std::vector<double>& row, Eigen::Index i) const
{
    const StudyReport& r = report_;
    row.push_back(r.measured(i));
    row.push_back(r.modelOriginal.size() ? r.modelOriginal(i) : std::nan(""));
    row.push_back(r.modelBefore(i));
    row.push_back(r.modelAfter(i));
    row.push_back(r.noise.sigma(i));
    row.push_back((r.measured(i) - r.modelBefore(i))/r.noise.sigma(i));
    row.push_back((r.measured(i) - r.modelAfter(i))/r.noise.sigma(i));
}

} // namespace gf
