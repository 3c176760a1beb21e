#include "io/i18n.hpp"

#include <clocale>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <libintl.h>

namespace phugoid::io {
namespace {

constexpr const char* domain = "phugoid";

Language current = Language::en;

bool set(const char* value) { return value != nullptr && *value != '\0'; }

bool has_catalog(const std::filesystem::path& dir) {
    std::error_code ec;
    return std::filesystem::is_regular_file(dir / "pt_BR" / "LC_MESSAGES" / "phugoid.mo", ec);
}

}  // namespace

std::optional<Language> parse_language(std::string_view name) {
    if (name == "en") return Language::en;
    if (name == "pt" || name == "pt_BR") return Language::pt;
    return std::nullopt;
}

Language language_from(const char* language, const char* lc_all, const char* lc_messages, const char* lang) {
    for (const char* value : {language, lc_all, lc_messages, lang})
        if (set(value)) return std::string_view(value).starts_with("pt") ? Language::pt : Language::en;
    return Language::en;
}

Language language_from_environment() {
    return language_from(std::getenv("LANGUAGE"), std::getenv("LC_ALL"), std::getenv("LC_MESSAGES"),
                         std::getenv("LANG"));
}

std::optional<std::string> catalog_directory() {
    namespace fs = std::filesystem;
    if (const char* dir = std::getenv("PHUGOID_LOCALEDIR"); set(dir) && has_catalog(dir)) return std::string(dir);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / PHUGOID_INSTALL_LOCALEDIR;
        if (has_catalog(installed)) return installed.string();
    }
    if (has_catalog(PHUGOID_BUILD_LOCALEDIR)) return std::string(PHUGOID_BUILD_LOCALEDIR);
    return std::nullopt;
}

LanguageScope::LanguageScope(Language language) : previous_(current) {
    current = Language::en;
    if (language == Language::en) return;
    const std::optional<std::string> dir = catalog_directory();
    if (!dir) {
        has_catalog_ = false;
        return;
    }
    // glibc ignores LANGUAGE when LC_MESSAGES is "C", and pt_BR.UTF-8 may not be generated: C.UTF-8 is
    // built in. LC_NUMERIC is never touched, so numbers keep their '.'.
    if (const char* m = std::setlocale(LC_MESSAGES, nullptr)) previous_messages_ = m;
    if (std::setlocale(LC_MESSAGES, "C.UTF-8") == nullptr) std::setlocale(LC_MESSAGES, "pt_BR.UTF-8");
    if (const char* l = std::getenv("LANGUAGE")) previous_LANGUAGE_ = l;
    setenv("LANGUAGE", "pt_BR", 1);
    changed_ = true;
    bindtextdomain(domain, dir->c_str());
    bind_textdomain_codeset(domain, "UTF-8");  // the report is UTF-8 whatever LC_CTYPE says
    has_catalog_ = *dgettext(domain, "") != '\0';  // the catalog's header entry: it was found and read
    if (has_catalog_) current = Language::pt;
}

LanguageScope::~LanguageScope() {
    current = previous_;
    if (!changed_) return;
    if (previous_LANGUAGE_) setenv("LANGUAGE", previous_LANGUAGE_->c_str(), 1);
    else unsetenv("LANGUAGE");
    if (previous_messages_) std::setlocale(LC_MESSAGES, previous_messages_->c_str());
}

Language current_language() { return current; }

const char* tr(const char* msgid) { return current == Language::en ? msgid : dgettext(domain, msgid); }

}  // namespace phugoid::io
