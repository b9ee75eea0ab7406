/*---------------------------------------------------------------------------*\
Description
    gf::Dictionary: OpenFOAM-syntax case dictionaries.

    Syntax: FoamFile header (read and skipped), `key value;`, sub-dictionaries
    `name { ... }`, lists `( ... )`, line (//) and block comments, `#include "file"`
    (relative to the including file), `$var` (scoped: this dictionary, then its
    parents), `$dict/key` and `$/top/key` paths, quoted strings, integers,
    floats, booleans (yes/no/on/off/true/false), units in brackets after a
    value: `0.04 [mm]`, `2 [d43]`.

    Every entry remembers the file and line it came from, so each error names
    them. Lookups return values in the units asked for (SI when asked in SI).

Usage
    gf::Dictionary dict = gf::Dictionary::read("system/pivDict");
    dict.setD43(0.8754e-3);                                 // resolves [d43]
    double pixelSize = cam.lookup<double>("pixelSize", "m");
    int passes       = dict.lookupOrDefault<int>("passes", 4);
    auto sizes       = piv.lookup<std::vector<double>>("windowSizes", "px");
    gf::Quantity w   = piv.lookupQuantity("windowSize");  // value + its own unit
    std::optional<gf::Unit> u = piv.lookupUnit("windowSizes");  // the unit of a list
    std::string law  = dict.lookupChoice("contactModel", {"hertz", "hooke"});
    const gf::Dictionary& passes = dict.subDict("passes");
    for (const gf::Entry& e : dict.entries()) ...            // file order
    std::vector<std::string> w = dict.unknownKeywords({"a", "b"});  // warnings
    piv.checkKeywords({"windowSizes", "deformation/interpolation"});  // throws
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Error.hpp"
#include "caseDict/Units.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace gf
{

struct Token
{
    enum class Kind { word, string, number, punctuation };

    Kind kind = Kind::word;
    std::string text;        //!< the word, the unquoted string, the number as written, or "(" ")" "[" "]"
    bool integer = false;    //!< a number without '.', 'e' or 'E'
    int line = 0;
    std::string file;

    double number() const;
};

//- A value with the unit it was written in (unit.text empty when none was given)
struct Quantity
{
    double value = 0.0;
    Unit unit;
    bool hasUnit = false;
    std::string keyword;
    std::string file;
    int line = 0;

    //- The value in `units`; throws when dimensions differ or a needed d43 is unknown
    double in(const std::string& units, double d43 = 0.0) const;
    bool inD43() const { return unit.d43Power != 0; }
};

class Dictionary;

struct Entry
{
    std::string keyword;
    std::vector<Token> tokens;                 //!< value tokens (empty for a dictionary)
    std::shared_ptr<Dictionary> dict;          //!< set for a sub-dictionary
    std::string file;
    int line = 0;

    //- Character spans in `file`'s text, for source-preserving edits
    //  (entryBegin..entryEnd covers the keyword through ';' or '}')
    std::size_t entryBegin = 0, entryEnd = 0, valueBegin = 0, valueEnd = 0;

    bool copied = false;                       //!< made by $var: its spans are the source's

    bool isDict() const { return static_cast<bool>(dict); }
    //- The value as it would be written: tokens joined by single spaces
    std::string valueText() const;
};

class Dictionary
{
public:
    Dictionary();
    explicit Dictionary(const std::string& name);
    //- Deep copies; sub-dictionaries are re-parented to the copy
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;

    //- Read a file; throws gf::Error with file and line on any syntax error
    static Dictionary read(const std::string& path);
    //- Parse text; `fileName` is used in messages and to resolve #include
    static Dictionary parse(const std::string& text, const std::string& fileName);

    // Access

        const std::string& name() const { return name_; }
        //- Slash path from the top, e.g. "pivDict/passes"
        std::string path() const;
        const std::string& file() const { return file_; }
        int line() const { return line_; }
        const std::vector<Entry>& entries() const { return entries_; }
        std::vector<std::string> keywords() const;
        bool found(const std::string& key) const;
        bool isDict(const std::string& key) const;
        const Entry* findEntry(const std::string& key) const;
        //- Entry by slash path "a/b/c"; nullptr when missing
        const Entry* findPath(const std::string& path) const;
        const Entry& lookupEntry(const std::string& key) const;
        const Dictionary& subDict(const std::string& key) const;
        Dictionary& subDict(const std::string& key);
        //- The sub-dictionary, or an empty one (named key, located here) when absent
        Dictionary subOrEmptyDict(const std::string& key) const;

    // Typed lookups. T: double, float, int, long, bool, std::string,
    // std::vector<double>, std::vector<int>, std::vector<std::string>.
    // Without units a dimensioned value is an error only when it carries a unit
    // other than a dimensionless one.

        template<class T> T lookup(const std::string& key) const;
        template<class T> T lookupOrDefault(const std::string& key, const T& deflt) const;

        //- Dimensioned: the value converted to `units` (the entry must carry a unit)
        template<class T> T lookup(const std::string& key, const std::string& units) const;
        template<class T> T lookupOrDefault
        (
            const std::string& key, const std::string& units, const T& deflt
        ) const;

        //- The number and the unit it was written in
        Quantity lookupQuantity(const std::string& key) const;

        //- The unit written after the value of `key` (a number or a list), none when
        //  there is no [unit]; an unknown unit is an error at the entry's file and line
        std::optional<Unit> lookupUnit(const std::string& key) const;

        //- A word that must be one of `choices`; the error lists them sorted
        std::string lookupChoice
        (
            const std::string& key, const std::vector<std::string>& choices
        ) const;
        std::string lookupChoiceOrDefault
        (
            const std::string& key, const std::vector<std::string>& choices,
            const std::string& deflt
        ) const;

    // Particle size for [d43] values (shared by the whole tree of this dictionary)

        void setD43(double d43Metres);
        double d43() const;   //!< 0 when not set

    // Checks

        //- One error per keyword not in `known`, the slash paths valid from
        //  here ("windowSizes", "deformation/interpolation"); a sub-dictionary
        //  with no path below it in `known` is not looked into. Each names
        //  file, line and keyword and the nearest valid keyword at its level,
        //  or where a keyword valid elsewhere belongs: "file: F at line L:
        //  unknown keyword 'x' in dictionary 'p' (did you mean 'y'?)"
        //  A path component "*" stands for any keyword ("sizes/*/width": the
        //  entries of every sub-dictionary of sizes are checked against width).
        std::vector<Error> keywordErrors(const std::vector<std::string>& known) const;
        //- keywordErrors as warning lines
        std::vector<std::string> unknownKeywords(const std::vector<std::string>& known) const;
        //- Throws the first of keywordErrors (the one rule for dictionaries
        //  read with checkKeywords: an unknown keyword is an error)
        void checkKeywords(const std::vector<std::string>& known) const;

    // Edit (in memory) and write

        //- Set (or add) `key` to the value parsed from `valueText`
        void set(const std::string& key, const std::string& valueText);
        Dictionary& addSubDict(const std::string& key);
        bool remove(const std::string& key);

        //- OpenFOAM syntax; with `header`, a FoamFile block naming `object`
        std::string str(bool header = false, const std::string& object = "") const;

    //- An error located at this dictionary (file, and line of `key` when found)
    Error error(const std::string& message, const std::string& key = "") const;

    //- `value` of `key` within its documented range, lo < value <= hi (lo <= value with
    //  closedLow, value < hi with openHigh); otherwise error() at the key's line naming the
    //  keyword, the value and the range: "'endTime' = 1e+308 s is outside (0, 1e+04] s".
    //  NaN is outside every range. Returns value.
    double requireRange(const std::string& key, double value, double lo, double hi,
                        bool closedLow = false, const std::string& unit = "",
                        bool openHigh = false) const;

private:
    friend class DictionaryParser;

    void reparentChildren();
    const Dictionary& top() const;

    std::string name_;
    std::string file_;
    int line_ = 0;
    const Dictionary* parent_ = nullptr;   //!< set inside one tree only; copies keep pathPrefix_
    std::string pathPrefix_;                //!< path of the parent, for a copied sub-dictionary
    double d43_ = 0.0;       //!< used on the top dictionary only
    std::vector<Entry> entries_;
};

//- Source-preserving edits of a dictionary file's text (comments and layout kept).
//  `path` is a slash path; missing parent dictionaries are created.
std::string setEntryInText(const std::string& text, const std::string& fileName,
                           const std::string& path, const std::string& valueText);
std::string removeEntryInText(const std::string& text, const std::string& fileName,
                              const std::string& path);

} // namespace gf

#include "caseDict/DictionaryLookup.hpp"
