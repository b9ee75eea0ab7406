/*---------------------------------------------------------------------------*\
Description
    Internal: the tokenizer and parser behind gf::Dictionary::read/parse.
    Tokens keep file, line and character offsets so that errors name the line
    and edits can keep the rest of the text as it is.
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <string>
#include <vector>

namespace gf
{

struct SourceToken : Token
{
    std::size_t begin = 0, end = 0;   //!< offsets in the file's text
};

//- Split `text` into tokens; throws on an unterminated string or comment
std::vector<SourceToken> tokenize(const std::string& text, const std::string& fileName);

class DictionaryParser
{
public:
    //- `includeStack` holds the canonical paths being read, to catch cycles
    DictionaryParser(std::vector<std::string> includeStack, bool followIncludes = true);

    void parseInto(Dictionary& dict, const std::string& text, const std::string& fileName);

    //- Offset of the closing '}' of each dictionary, by slash path ("" = top: end of text)
    const std::vector<std::pair<std::string, std::size_t>>& bodyEnds() const { return bodyEnds_; }

private:
    void parseBody(Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
                   bool braced, const std::string& fileName, const std::string& text);
    //- #include, #includeIfPresent, #inputMode at tokens[i] (false: not a directive)
    bool directive(Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
                   const std::string& fileName);
    //- A lone $var: the dictionary's entries merged here (false: not a variable)
    bool mergeVariable(Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
                       const std::string& fileName) const;
    //- `keyword { ... }` from the '{' at tokens[i]
    void subDictionary(Dictionary& dict, Entry entry, const std::vector<SourceToken>& tokens,
                       std::size_t& i, const std::string& fileName, const std::string& text);
    //- The index of the ';' that ends the value starting at tokens[i] (outside lists)
    static std::size_t valueEnd(const Entry& entry, const std::vector<SourceToken>& tokens,
                                std::size_t i, const std::string& fileName);
    //- `keyword $dict;`: a copy of that dictionary (false: the value is not one)
    bool copiedDictionary(Dictionary& dict, Entry& entry, const std::vector<SourceToken>& tokens,
                          std::size_t first, std::size_t last) const;
    void include(Dictionary& dict, const std::string& target, const SourceToken& at,
                 bool optional);
    std::vector<Token> expand(const Dictionary& scope, const std::vector<SourceToken>& tokens,
                              std::size_t first, std::size_t last) const;
    const Entry* resolveVariable(const Dictionary& scope, const std::string& name,
                                 const Token& at) const;
    void addEntry(Dictionary& dict, Entry entry) const;

    std::vector<std::string> includeStack_;
    bool followIncludes_;
    std::vector<std::pair<std::string, std::size_t>> bodyEnds_;
};

} // namespace gf
