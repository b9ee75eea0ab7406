/*---------------------------------------------------------------------------*\
Description
    Depth-averaged erosion-deposition (bulking-debulking) laws, selected by
    name at run time (paper §4.4, Fig 10). A law gives the rate at which the
    bed is lowered, dz_bed/dt = -erosionRate, from the flow state of one time:
    depth-averaged velocity v_f, its rate of change dv_f/dt and thickness h.
    erosionRate > 0 is erosion (bulking), < 0 deposition (debulking).

    Built in:
        bernard2014         Bernard et al. 2014, eqs 7-9       (Bernard2014.hpp)
        fagentsBaloga2006   Fagents & Baloga 2006, eqs 10-12   (FagentsBaloga2006.hpp)

    A law has named parameters; one of them can be calibrated so that the
    predicted maximum erosion depth matches the observed one (BedLevelModel).

    Adding a law: derive from gf::ErosionLaw and register it in any linked
    translation unit (an executable or a library object file that is used):

        static gf::ErosionLaw::Registrar<MyLaw> registerMyLaw("myLaw");

    where MyLaw has a constructor MyLaw(const gf::Dictionary& coeffs, double d43).
    The built-in laws are registered by ErosionLaw.cpp itself, so that a
    static library cannot drop them.

Usage
    std::unique_ptr<gf::ErosionLaw> law = gf::ErosionLaw::New("fagentsBaloga2006", coeffs, d43);
    double rate = law->erosionRate({v, dvdt, h});
    law->setParameter("lambda", 0.95);
    std::vector<std::string> valid = gf::ErosionLaw::names();   // sorted
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

//- The depth-averaged flow over the bed at one time (SI)
struct FlowState
{
    double velocity = 0.0;       //!< v_f [m/s]
    double acceleration = 0.0;   //!< dv_f/dt [m/s^2]
    double thickness = 0.0;      //!< h [m]
};

class ErosionLaw
{
public:
    using Factory = std::function<std::unique_ptr<ErosionLaw>(const Dictionary& coeffs, double d43)>;

    //- Registers Law under `name` when constructed (a static object)
    template<class Law>
    struct Registrar
    {
        explicit Registrar(const std::string& name)
        {
            ErosionLaw::add(name, [](const Dictionary& coeffs, double d43)
            {
                return std::unique_ptr<ErosionLaw>(new Law(coeffs, d43));
            });
        }
    };

    virtual ~ErosionLaw() = default;

    //- The law `name`; an unknown name throws gf::Error listing the valid names, sorted
    static std::unique_ptr<ErosionLaw> New(const std::string& name, const Dictionary& coeffs, double d43);
    static std::vector<std::string> names();
    //- Register (or replace) a law
    static void add(const std::string& name, Factory factory);

    virtual std::string type() const = 0;
    //- Rate of bed lowering [m/s]; 0 when there is no flow (v_f <= 0 or h <= 0)
    virtual double erosionRate(const FlowState& flow) const = 0;

    //- Names of the parameters (the first is calibrated by default)
    virtual std::vector<std::string> parameterNames() const = 0;
    virtual double parameter(const std::string& name) const = 0;
    virtual void setParameter(const std::string& name, double value) = 0;
    //- Range a calibration searches, and whether to search it on a log scale
    virtual std::pair<double, double> parameterRange(const std::string& name) const = 0;
    virtual bool logarithmicRange(const std::string& name) const { return true; }
    //- Units of a parameter as written in the dictionary and in the outputs
    virtual std::string parameterUnits(const std::string& name) const = 0;

protected:
    //- Error for a parameter name the law does not have
    Error unknownParameter(const std::string& name) const;
};

} // namespace gf
