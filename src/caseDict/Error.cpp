#include "caseDict/Error.hpp"

namespace gf
{

Error::Error(const std::string& message)
:
    std::runtime_error(message),
    message_(message)
{
    compose();
}

Error& Error::at(const std::string& file, int line)
{
    file_ = file;
    line_ = line;
    compose();
    return *this;
}

Error& Error::inDictionary(const std::string& dictPath)
{
    dictPath_ = dictPath;
    compose();
    return *this;
}

Error& Error::forKeyword(const std::string& keyword)
{
    keyword_ = keyword;
    compose();
    return *this;
}

Error Error::undefinedKeyword
(
    const std::string& file, int line,
    const std::string& dictPath, const std::string& keyword
)
{
    Error e("keyword '" + keyword + "' is undefined in dictionary '" + dictPath + "'");
    e.at(file, line).inDictionary(dictPath).forKeyword(keyword);
    return e;
}

void Error::compose()
{
    text_.clear();
    if (!file_.empty())
    {
        text_ = "file: " + file_;
        if (line_ > 0)
        {
            text_ += " at line " + std::to_string(line_);
        }
        text_ += ": ";
    }
    text_ += message_;
}

} // namespace gf
