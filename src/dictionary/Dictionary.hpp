#pragma once
// The dictionary class family: an Entry carries its keyword and where it came from; it holds either the tokens
// of a primitive value or a sub-dictionary with a scoped name (bodies/float).
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/Errors.hpp"
#include "dictionary/Token.hpp"

namespace ofreq::dict {

class Dictionary;

class Entry {
public:
    Entry(std::string keyword, const SourceFile* file, int firstLine, std::string path)
        : keyword_(std::move(keyword)),
          file_(file),
          firstLine_(firstLine),
          lastLine_(firstLine),
          path_(std::move(path)) {}
    Entry(const Entry& other);
    Entry& operator=(const Entry&) = delete;
    Entry(Entry&&) noexcept = default;
    Entry& operator=(Entry&&) noexcept = default;
    ~Entry();

    const std::string& keyword() const { return keyword_; }
    const std::string& path() const { return path_; }  // scoped keyword: bodies/float/mass
    bool isDict() const { return static_cast<bool>(dict_); }
    const Dictionary& dict() const;  // throws InputError if this is a primitive entry
    const std::vector<Token>& tokens() const { return tokens_; }
    const SourceFile* file() const { return file_; }
    int firstLine() const { return firstLine_; }
    int lastLine() const { return lastLine_; }
    SourceLocation location() const;
    // Whether the entry came from a #include or a $macro merge, so that a later entry may override it.
    bool inherited() const { return inherited_; }

    // Building (the parser only).
    std::vector<Token>& tokens() { return tokens_; }
    void setDict(std::unique_ptr<Dictionary> d);
    void setLastLine(int line) { lastLine_ = line; }
    void setInherited(bool v) { inherited_ = v; }
    void rescope(const std::string& parentPath);

private:
    std::string keyword_;
    const SourceFile* file_;
    int firstLine_, lastLine_;
    std::string path_;
    bool inherited_ = false;
    std::vector<Token> tokens_;
    std::unique_ptr<Dictionary> dict_;
};

class Dictionary {
public:
    Dictionary(std::string path, const SourceFile* file, int firstLine, std::shared_ptr<SourceSet> sources)
        : path_(std::move(path)),
          file_(file),
          firstLine_(firstLine),
          lastLine_(firstLine),
          sources_(std::move(sources)) {}

    const std::string& path() const { return path_; }
    const std::vector<Entry>& entries() const { return entries_; }
    SourceLocation location() const;

    const Entry* find(std::string_view keyword) const;
    bool has(std::string_view keyword) const { return find(keyword) != nullptr; }
    // The entry, or an InputError "keyword mass is undefined in dictionary bodies/float".
    const Entry& lookup(std::string_view keyword) const;
    const Dictionary& subDict(std::string_view keyword) const;
    // An error naming the first keyword not in `allowed` (FoamFile excepted), and what is allowed.
    void allowOnly(std::initializer_list<std::string_view> allowed) const;
    void allowOnly(const std::vector<std::string>& allowed) const;

    // The FoamFile header, if the file has one.
    const Dictionary* header() const;
    // An error unless the header (when present) declares `class expected`.
    void checkClass(std::string_view expected) const;

    // Building (the parser only). add() appends an entry (the caller has checked that its keyword is new);
    // findMutable() finds one to replace; entries() may change entries but never their keywords.
    void add(Entry&& e);
    Entry* findMutable(std::string_view keyword);
    std::vector<Entry>& entries() { return entries_; }
    void setLastLine(int line) { lastLine_ = line; }
    void setPath(std::string p) { path_ = std::move(p); }
    const std::shared_ptr<SourceSet>& sources() const { return sources_; }

private:
    std::size_t indexOf(std::string_view keyword) const;  // entries_.size() when absent
    void insertIndex(std::size_t i);

    std::string path_;
    const SourceFile* file_;
    int firstLine_, lastLine_;
    std::vector<Entry> entries_;
    // Keyword lookup in O(1), so that reading a dictionary of N entries is O(N), not O(N^2): an open-addressing
    // table of entry positions + 1 (0: empty), kept at most half full; built once a dictionary has
    // indexedFrom entries (below that a scan is as fast).
    static constexpr std::size_t indexedFrom = 16;
    std::vector<std::uint32_t> index_;
    std::shared_ptr<SourceSet> sources_;  // keeps the text that the tokens point into alive
};

}  // namespace ofreq::dict
