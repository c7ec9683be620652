#pragma once
// The one command-line front end of every importer (argList style, as OpenFOAM's): the options every importer
// shares (-case -bodies/-body -referencePoint -rho -g -symmetry -help -version), each importer's own options from
// a small table, one parser for list options, one error form ("<app>: error: ...", exit status 1, nothing
// written), and the one write of the result through the case transaction. Options: docs/importers/README.md.
#include <functional>
#include <string>
#include <vector>

#include "core/Log.hpp"
#include "importers/ImportRequest.hpp"
#include "importers/ImportedCase.hpp"

namespace ofreq::import {

// One option of one importer: `argument` names its value in messages ("L"), empty for a flag (then `set` gets "").
struct ImporterOption {
    std::string name;
    std::string argument;
    std::function<void(const std::string& value)> set;  // throws InputError on a bad value
};

struct ImporterSpec {
    std::string app;                  // "wamitToOFreq"
    std::string title;                // the banner's "<app> <version>: <title>"
    const char* usage = "";           // -help
    std::string inputName;            // the one argument in messages: "PREFIX"
    std::string inputLabel;           // the banner line "<inputLabel>: <input>"
    std::string missingInput;         // the message when the argument is not given
    std::vector<std::string> shared;  // the shared options it takes, of -bodies -body -referencePoint -rho -g
    std::vector<ImporterOption> options;
};

struct ImporterCommandLine {
    ImportRequest request;
    bool help = false, version = false;
    Log notes;  // an old option spelling
};

// Parses argv[1..] (exposed for tests). Throws InputError ("-g: found nothing after it, expected its value").
ImporterCommandLine parseImporterCommandLine(const std::vector<std::string>& args, const ImporterSpec& spec);

// '(a b c)' -> names (the one name rule of core/Names, distinct); '((x y z) (x y z))', '(x y z)' or
// 'NAME (x y z)' -> points, each coordinate from -1e6 to 1e6 m. `option` names the option in messages.
std::vector<std::string> parseNameList(const std::string& text, const std::string& option);
std::vector<ReferencePoint> parsePointList(const std::string& text, const std::string& option);

// A positive finite number (-rho, -g, -ulen), else InputError "-rho: found '-5', expected a positive number".
double parsePositiveOption(const std::string& option, const std::string& text);

using ImportFunction = std::function<ImportedCase(const ImportRequest&, Log&)>;

// The whole application: parse, import, declare -symmetry, write (creating a missing -case folder, removed again
// if the write fails), log. Returns the exit status.
int importerMain(int argc, char** argv, const ImporterSpec& spec, const ImportFunction& import);

// The ImportFunction of an importer `ImportedCase importX(const ImportRequest&, const XOptions&, Log&)` that
// the command line gives no options of its own: it runs with XOptions{}.
template <class Options>
ImportFunction withDefaultOptions(ImportedCase (*importX)(const ImportRequest&, const Options&, Log&)) {
    return [importX](const ImportRequest& r, Log& log) { return importX(r, Options{}, log); };
}

}  // namespace ofreq::import
