/*---------------------------------------------------------------------------*\
Description
    gf::Error: the one exception type of granularFoam. It carries where the
    problem is (file, line, dictionary path, keyword) so that an executable can
    print one line such as

        file: cases/chuteFixed38/system/pivDict at line 12: keyword 'windowSizes'
        is undefined in dictionary 'pivDict/passes'

    Libraries throw it; executables catch it once in main(), print what(), exit 1.

Usage
    throw gf::Error("window size 3 px is smaller than 4 px").at(file, line);
    throw gf::Error::undefinedKeyword(file, line, "pivDict/passes", "windowSizes");
\*---------------------------------------------------------------------------*/
#pragma once

#include <stdexcept>
#include <string>

namespace gf
{

class Error : public std::runtime_error
{
public:
    explicit Error(const std::string& message);

    //- Attach a location; line 0 means "the file as a whole"
    Error& at(const std::string& file, int line = 0);
    Error& inDictionary(const std::string& dictPath);
    Error& forKeyword(const std::string& keyword);

    const std::string& message() const { return message_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& dictPath() const { return dictPath_; }
    const std::string& keyword() const { return keyword_; }

    //- The full one-line text: "file: F at line L: message"
    const char* what() const noexcept override { return text_.c_str(); }

    static Error undefinedKeyword
    (
        const std::string& file, int line,
        const std::string& dictPath, const std::string& keyword
    );

private:
    void compose();

    std::string message_;
    std::string file_;
    int line_ = 0;
    std::string dictPath_;
    std::string keyword_;
    std::string text_;
};

} // namespace gf
