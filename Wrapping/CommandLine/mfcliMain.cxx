// Entry point of the `metricfields` tool: global options, subcommand dispatch, help.
#include "mfcli.h"
#include "mfcliRunFolder.h"
#include "mfcliSignals.h"

#include "mfInputFile.h"

#include "vtkLogger.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

namespace mfcli {
std::vector<Command>& commands()
{
  static std::vector<Command> registry;
  return registry;
}

Registrar::Registrar(Command command)
{
  commands().push_back(std::move(command));
}

Settings& settings()
{
  static Settings s;
  return s;
}

std::string Arguments::string(const std::string& name, const std::string& fallback) const
{
  auto it = values.find(name);
  return it == values.end() || it->second.empty() ? fallback : it->second.front();
}

std::string Arguments::required(const std::string& name) const
{
  if (!has(name)) {
    throw UsageError("missing required option " + name);
  }
  return string(name);
}

double Arguments::real(const std::string& name, double fallback) const
{
  if (!has(name)) {
    return fallback;
  }
  const std::string text = string(name);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE) {
    throw UsageError("option " + name + " expects a number, got '" + text + "'");
  }
  return value;
}

long long Arguments::integer(const std::string& name, long long fallback) const
{
  if (!has(name)) {
    return fallback;
  }
  const std::string text = string(name);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE) {
    throw UsageError("option " + name + " expects an integer, got '" + text + "'");
  }
  return value;
}

std::vector<double> Arguments::reals(const std::string& name) const
{
  std::vector<double> result;
  auto it = values.find(name);
  if (it == values.end()) {
    return result;
  }
  for (const std::string& text : it->second) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    // Same rules as real(): an overflowing "1e400" is an error, not infinity.
    if (end == text.c_str() || *end != '\0' || errno == ERANGE) {
      throw UsageError("option " + name + " expects numbers, got '" + text + "'");
    }
    result.push_back(value);
  }
  return result;
}

void Arguments::expectPositional(std::size_t n, const char* what) const
{
  if (positional.size() != n) {
    std::ostringstream msg;
    msg << "expected " << what << " (" << n << " positional argument" << (n == 1 ? "" : "s")
        << "), got " << positional.size();
    throw UsageError(msg.str());
  }
}
} // namespace mfcli

namespace {
const std::vector<mfcli::Option>& globalOptions()
{
  static const std::vector<mfcli::Option> options = {
    {"--threads", 1, "N", "worker threads (default: all cores)"},
    {"--quiet", 0, "", "no progress bar and no summary on stdout"},
    {"--help", 0, "", "show help"},
  };
  return options;
}

void printOptions(std::ostream& os, const std::vector<mfcli::Option>& options)
{
  for (const auto& o : options) {
    std::string left = "  " + o.name;
    if (o.values > 0) {
      left += " " + o.metavar;
    }
    os << left;
    os << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << "\n";
  }
}

void printMainHelp(std::ostream& os)
{
  os << "metricfields: frame fields for hexahedral meshing in a user-defined metric\n\n"
        "Usage: metricfields [--threads N] [--quiet] <command> [options]\n"
        "       metricfields <command> --help\n\nCommands:\n";
  auto sorted = mfcli::commands();
  std::sort(sorted.begin(), sorted.end(), [](const mfcli::Command& a, const mfcli::Command& b) {
    return a.name < b.name;
  });
  for (const auto& c : sorted) {
    os << "  " << c.name << std::string(c.name.size() < 16 ? 16 - c.name.size() : 1, ' ')
       << c.summary << "\n";
  }
  os << "\nCommon options:\n";
  printOptions(os, globalOptions());
  os << "\nExit status: 0 success; 1 the input data is bad or the computation failed; 2 usage "
        "error\n"
        "(unknown option, missing value, an option given twice, or a value out of its range such\n"
        "as --eps 0, --k 1e300, a --matrix that is not positive definite, a degenerate --box).\n"
        "Outputs are VTK XML files (.vtu, .vti, .vtp) that ParaView reads.\n";
}

void printCommandHelp(std::ostream& os, const mfcli::Command& c)
{
  os << "metricfields " << c.name << ": " << c.summary << "\n\nUsage:\n" << c.usage << "\n";
  if (!c.options.empty()) {
    os << "\nOptions:\n";
    printOptions(os, c.options);
  }
  os << "\nCommon options:\n";
  printOptions(os, globalOptions());
}

const mfcli::Option* findOption(const std::vector<mfcli::Option>& options, const std::string& name)
{
  for (const auto& o : options) {
    if (o.name == name) {
      return &o;
    }
  }
  return nullptr;
}

// Parses argv[first..] against the command's and the global options.
mfcli::Arguments parse(const mfcli::Command& command, int argc, char* argv[], int first)
{
  mfcli::Arguments args;
  for (int i = first; i < argc; ++i) {
    const std::string token = argv[i];
    if (token.size() > 2 && token.compare(0, 2, "--") == 0) {
      const mfcli::Option* option = findOption(command.options, token);
      if (!option) {
        option = findOption(globalOptions(), token);
      }
      if (!option) {
        throw mfcli::UsageError("unknown option " + token);
      }
      // A second occurrence would silently replace the first: refused.
      if (args.has(token)) {
        throw mfcli::UsageError("option " + token + " is given twice: give it once");
      }
      auto& values = args.values[token];
      for (int k = 0; k < option->values; ++k) {
        // The next option ends the values (negative numbers start with one '-' only): --matrix
        // with 8 numbers used to swallow "-o" and report a missing -o.
        const bool nextIsOption =
          i + 1 < argc &&
          (std::string(argv[i + 1]) == "-o" || std::string(argv[i + 1]).compare(0, 2, "--") == 0);
        if (i + 1 >= argc || nextIsOption) {
          throw mfcli::UsageError("option " + token + " needs " + std::to_string(option->values) +
                                  " value" + (option->values == 1 ? "" : "s") + ", got " +
                                  std::to_string(k));
        }
        values.emplace_back(argv[++i]);
      }
    } else if (token == "-o") {
      if (i + 1 >= argc) {
        throw mfcli::UsageError("option -o needs a value");
      }
      if (args.has("-o")) {
        throw mfcli::UsageError("option -o is given twice: give it once");
      }
      args.values["-o"] = {argv[++i]};
    } else {
      args.positional.push_back(token);
    }
  }
  return args;
}

void applyGlobalOptions(const mfcli::Arguments& args)
{
  mfcli::settings().quiet = args.has("--quiet");
  // ParaView's VTK defaults to the sequential SMP backend; select threads explicitly.
  vtkSMPTools::SetBackend("STDThread");
  const long long threads = args.integer("--threads", 0);
  if (threads < 0 || threads > 1024) {
    throw mfcli::UsageError("--threads must be between 0 (all cores) and 1024");
  }
  mfcli::settings().threads = static_cast<int>(threads);
  vtkSMPTools::Initialize(static_cast<int>(threads));
}
} // namespace

int main(int argc, char* argv[])
{
  // VTK's logger would print every error a second time, with file and pointer noise; the CLI
  // reports errors itself (mfcli::update).
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  mfcli::installSignalCleanup();
  // Global options may precede the command name.
  int commandIndex = 1;
  std::vector<std::string> leading;
  while (commandIndex < argc && argv[commandIndex][0] == '-') {
    const std::string token = argv[commandIndex];
    if (token == "--help" || token == "-h") {
      printMainHelp(std::cout);
      return mfcli::ExitOk;
    }
    if (token == "--version") {
      std::cout << "metricfields " << METRICFIELDS_VERSION << "\n";
      return mfcli::ExitOk;
    }
    leading.push_back(token);
    if (token == "--threads" && commandIndex + 1 < argc) {
      leading.emplace_back(argv[++commandIndex]);
    }
    ++commandIndex;
  }
  if (commandIndex >= argc) {
    printMainHelp(std::cerr);
    return mfcli::ExitUsage;
  }
  const std::string name = argv[commandIndex];
  const mfcli::Command* command = nullptr;
  for (const auto& c : mfcli::commands()) {
    if (c.name == name) {
      command = &c;
    }
  }
  if (!command) {
    std::cerr << "metricfields: unknown command '" << name << "' (see metricfields --help)\n";
    return mfcli::ExitUsage;
  }
  try {
    std::vector<char*> all;
    all.push_back(argv[0]);
    for (auto& s : leading) {
      all.push_back(&s[0]);
    }
    for (int i = commandIndex + 1; i < argc; ++i) {
      all.push_back(argv[i]);
    }
    const mfcli::Arguments args = parse(*command, static_cast<int>(all.size()), all.data(), 1);
    if (args.has("--help")) {
      printCommandHelp(std::cout, *command);
      return mfcli::ExitOk;
    }
    applyGlobalOptions(args);
    // A command writing into a run folder holds its lock from before it reads its inputs until
    // its files are in place. `run` locks its -o, the folder itself (here its parent would be).
    std::unique_ptr<mfcli::FolderLock> lock;
    if (args.has("-o") && command->name != "run") {
      // Found only at the final rename otherwise, after all the work.
      mfcli::refuseDirectory(args.string("-o"), "-o names the file to write");
      lock = mfcli::FolderLock::ofFolderOf(args.string("-o"));
    }
    mfcli::info(command->run(args));
    return mfcli::ExitOk;
  } catch (const mfcli::UsageError& e) {
    std::cerr << "metricfields " << name << ": " << e.what() << "\n\nUsage:\n"
              << command->usage << "\n(see metricfields " << name << " --help)\n";
    return mfcli::ExitUsage;
  } catch (const std::exception& e) {
    // Messages may quote what a reader could not parse: never echo binary bytes to a terminal.
    std::cerr << "metricfields " << name << ": error: " << mf::printable(e.what(), 4000) << "\n";
    return mfcli::ExitFailure;
  }
}
