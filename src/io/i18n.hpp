// The report's words in English or Brazilian Portuguese, through GNU gettext (glibc's libintl) and
// the catalog src/i18n/pt_BR.po, compiled at build time to locale/pt_BR/LC_MESSAGES/phugoid.mo.
// Only labels are translated: numbers, CSV headers, JSON keys and error messages never change.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace phugoid::io {

enum class Language { en, pt };

// --lang's value: "en", or "pt" / "pt_BR" (Brazilian Portuguese); nullopt for anything else.
std::optional<Language> parse_language(std::string_view name);

// The language the environment asks for: the first of LANGUAGE (a ':' list), LC_ALL, LC_MESSAGES and
// LANG that is set and not empty decides, Portuguese when it starts with "pt". Unlike glibc, LANGUAGE
// counts even when the locale is C, since a machine may have no pt_BR locale generated.
Language language_from(const char* language, const char* lc_all, const char* lc_messages, const char* lang);
Language language_from_environment();

// The directory holding pt_BR/LC_MESSAGES/phugoid.mo: $PHUGOID_LOCALEDIR, else ../share/locale beside
// the executable (an installed binary), else the build tree's locale directory; nullopt if none has it.
std::optional<std::string> catalog_directory();

// Selects `language` for tr() for the scope's lifetime, then restores the previous one. Portuguese
// needs the catalog: without one the scope stays English and `has_catalog()` is false. Portuguese
// sets LANGUAGE=pt_BR and LC_MESSAGES=C.UTF-8 for the scope (the process's: one scope at a time).
class LanguageScope {
public:
    explicit LanguageScope(Language language);
    ~LanguageScope();
    LanguageScope(const LanguageScope&) = delete;
    LanguageScope& operator=(const LanguageScope&) = delete;

    bool has_catalog() const { return has_catalog_; }

private:
    Language previous_;
    bool changed_ = false;  // LANGUAGE and LC_MESSAGES, to be put back
    std::optional<std::string> previous_LANGUAGE_, previous_messages_;
    bool has_catalog_ = true;
};

Language current_language();

// The translation of `msgid` in the current language; `msgid` itself in English. format_arg: a
// printf format passed through tr() is checked against its arguments as the literal msgid.
[[gnu::format_arg(1)]] const char* tr(const char* msgid);

// `msgid` as it is, marked for the catalogue (src/i18n/extract.sh's keywords): a label kept in a table
// of names and translated by tr() where it is shown.
constexpr const char* tr_later(const char* msgid) { return msgid; }

// A translated fmt format string, formatted: trf("Roots ({})", tr("stable")).
template <typename... Args>
std::string trf(const char* format, const Args&... args) {
    return fmt::vformat(tr(format), fmt::make_format_args(args...));
}

}  // namespace phugoid::io
