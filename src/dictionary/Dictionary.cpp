#include "dictionary/Dictionary.hpp"

#include <algorithm>
#include <functional>

#include "core/Text.hpp"

namespace ofreq::dict {

Entry::Entry(const Entry& other)
    : keyword_(other.keyword_),
      file_(other.file_),
      firstLine_(other.firstLine_),
      lastLine_(other.lastLine_),
      path_(other.path_),
      inherited_(other.inherited_),
      tokens_(other.tokens_),
      dict_(other.dict_ ? std::make_unique<Dictionary>(*other.dict_) : nullptr) {}

Entry::~Entry() = default;

const Dictionary& Entry::dict() const {
    if (!dict_) {
        std::string shown;
        for (const Token& t : tokens_) {
            if (shown.size() > 40) {
                shown += " ...";
                break;
            }
            const bool tight = t.isPunct(')') || (!shown.empty() && shown.back() == '(');
            if (!shown.empty() && !tight) shown += ' ';
            shown += t.kind == Token::Kind::String ? "\"" + printable(t.text) + "\"" : printable(t.text);
        }
        throw InputError(location(), "found the value '" + shown + "', expected a sub-dictionary { ... }");
    }
    return *dict_;
}

SourceLocation Entry::location() const {
    return {file_ ? file_->displayName : std::string(), firstLine_, lastLine_, path_};
}

void Entry::setDict(std::unique_ptr<Dictionary> d) {
    dict_ = std::move(d);
}

void Entry::rescope(const std::string& parentPath) {
    path_ = parentPath.empty() ? keyword_ : parentPath + "/" + keyword_;
    if (dict_) {
        dict_->setPath(path_);
        for (Entry& e : dict_->entries()) e.rescope(path_);
    }
}

SourceLocation Dictionary::location() const {
    return {file_ ? file_->displayName : std::string(), firstLine_, lastLine_, path_};
}

std::size_t Dictionary::indexOf(std::string_view keyword) const {
    if (index_.empty()) {
        for (std::size_t i = 0; i < entries_.size(); ++i)
            if (entries_[i].keyword() == keyword) return i;
        return entries_.size();
    }
    const std::size_t mask = index_.size() - 1;
    const std::size_t hash = std::hash<std::string_view>{}(keyword);
    for (std::size_t slot = hash & mask;; slot = (slot + 1) & mask) {
        const std::uint32_t k = index_[slot];
        if (k == 0) return entries_.size();
        if (entries_[k - 1].keyword() == keyword) return k - 1;
    }
}

void Dictionary::insertIndex(std::size_t i) {
    const std::size_t mask = index_.size() - 1;
    std::size_t slot = std::hash<std::string_view>{}(entries_[i].keyword()) & mask;
    while (index_[slot] != 0) slot = (slot + 1) & mask;
    index_[slot] = static_cast<std::uint32_t>(i + 1);
}

void Dictionary::add(Entry&& e) {
    entries_.push_back(std::move(e));
    if (entries_.size() < indexedFrom) return;
    if (2 * entries_.size() <= index_.size()) {
        insertIndex(entries_.size() - 1);
        return;
    }
    std::size_t size = 64;
    while (size < 4 * entries_.size()) size *= 2;
    index_.assign(size, 0);
    for (std::size_t i = 0; i < entries_.size(); ++i) insertIndex(i);
}

const Entry* Dictionary::find(std::string_view keyword) const {
    const std::size_t i = indexOf(keyword);
    return i < entries_.size() ? &entries_[i] : nullptr;
}

Entry* Dictionary::findMutable(std::string_view keyword) {
    const std::size_t i = indexOf(keyword);
    return i < entries_.size() ? &entries_[i] : nullptr;
}

const Entry& Dictionary::lookup(std::string_view keyword) const {
    if (const Entry* e = find(keyword)) return *e;
    SourceLocation where = location();
    where.path.clear();
    throw InputError(where, "keyword " + quoteInput(keyword) + " is undefined in dictionary " +
                                (path_.empty() ? std::string("(top level)") : quotePath(path_)));
}

const Dictionary& Dictionary::subDict(std::string_view keyword) const {
    return lookup(keyword).dict();
}

namespace {
template <class List>
void allowOnlyImpl(const Dictionary& d, const List& allowed) {
    for (const Entry& e : d.entries()) {
        if (e.keyword() == "FoamFile") continue;
        bool ok = false;
        for (const auto& a : allowed)
            if (e.keyword() == a) {
                ok = true;
                break;
            }
        if (ok) continue;
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        throw InputError(e.location(),
                         "found the unknown keyword " + quoteInput(e.keyword()) + ", expected one of: " + list);
    }
}
}  // namespace

void Dictionary::allowOnly(std::initializer_list<std::string_view> allowed) const {
    allowOnlyImpl(*this, allowed);
}
void Dictionary::allowOnly(const std::vector<std::string>& allowed) const {
    allowOnlyImpl(*this, allowed);
}

const Dictionary* Dictionary::header() const {
    const Entry* e = find("FoamFile");
    return e && e->isDict() ? &e->dict() : nullptr;
}

void Dictionary::checkClass(std::string_view expected) const {
    const Dictionary* h = header();
    if (!h) return;  // the parser has checked that a FoamFile entry is a well-formed header
    const Entry* c = h->find("class");
    if (!c) return;
    const auto& t = c->tokens();
    if (t.size() != 1 || t[0].text != expected)
        throw InputError(c->location(), "found class " + (t.empty() ? std::string("(empty)") : quoteInput(t[0].text)) +
                                            ", expected class " + std::string(expected));
}

}  // namespace ofreq::dict
