#include "cli/executive.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#ifdef SINEW_HAVE_LIBEDIT
#include <editline/readline.h>
#endif

#include "interp/dict.h"
#include "interp/line_input.h"

namespace sinew::cli {

using namespace interp;

namespace {

// Ghostscript's prompt with GS replaced: PS> on an empty operand stack, PS<n> otherwise.
std::string prompt(const Interpreter& I) {
  return I.count() == 0 ? "PS>" : "PS<" + std::to_string(I.count()) + ">";
}

// One line of input without its newline; nullopt at the end of input.
std::optional<std::string> readLine(const std::string& promptText, bool lineEditing) {
#ifdef SINEW_HAVE_LIBEDIT
  if (lineEditing) {
    char* line = readline(promptText.c_str());
    if (!line) return std::nullopt;
    std::string text(line);
    std::free(line);
    return text;
  }
#endif
  std::fputs(promptText.c_str(), stdout);
  std::fflush(stdout);
  std::string text;
  int c;
  while ((c = std::getchar()) != EOF && c != '\n') text += static_cast<char>(c);
  if (c == EOF && text.empty()) return std::nullopt;
  return text;
}

// A statement: lines read until every procedure, string and dictionary opened is closed.
std::optional<std::string> readStatement(Interpreter& I, bool lineEditing) {
  std::optional<std::string> line = readLine(prompt(I), lineEditing);
  if (!line) return std::nullopt;
  std::string text = *line + "\n";
  while (!isCompleteStatement(text)) {
    line = readLine("", lineEditing);  // Ghostscript prompts nothing for continuation lines
    if (!line) break;
    text += *line + "\n";
  }
#ifdef SINEW_HAVE_LIBEDIT
  if (lineEditing && text.find_first_not_of(" \t\r\n") != std::string::npos) {
    std::string entry = text.substr(0, text.size() - 1);
    add_history(entry.c_str());
  }
#endif
  return text;
}

// Runs one statement in a stopped context; an error is reported by errordict's handleerror
// and the operand stack is left as the error found it.
void runStatement(Interpreter& I, const std::string& text) {
  Object program = I.newFileObject(
      std::make_shared<MemoryStream>(std::vector<uint8_t>(text.begin(), text.end()), "%statementedit"), true);
  size_t depth = I.execStack().size();
  I.pushExec(I.operatorObject("%stopped_push"));
  I.pushExec(I.operatorObject("%run_barrier"));
  I.pushExec(program);
  I.run(depth);
  if (I.quitRequested || I.count() == 0 || I.operand(0).type != Type::Boolean) return;
  bool stopped = I.operand(0).boolean;
  I.pop();
  if (!stopped) return;
  const Object* newerror = dictFindName(I.dollarError.dict, I.names.newerror);
  if (!newerror || newerror->type != Type::Boolean || !newerror->boolean) return;  // a plain stop
  if (const Object* handler = dictFindName(I.errordict.dict, I.vm.names.intern("handleerror"))) {
    I.execStack().push_back(*handler);
    I.run(depth);
  }
  dictPut(I.vm, I.dollarError.dict, Object::makeName(I.names.newerror, false), Object::makeBool(false));
}

}  // namespace

int runExecutive(Interpreter& I, const ExecutiveOptions& options) {
  if (!options.quiet) {
    I.out().write("sinew 0.1.0 - a PostScript interpreter\n");
  }
  for (;;) {
    I.out().flush();
    std::optional<std::string> statement = readStatement(I, options.lineEditing);
    if (!statement) break;
    runStatement(I, *statement);
    if (I.quitRequested) break;
  }
  I.out().flush();
  if (I.budgetExhausted()) {
    I.reportError(I.out());
    return 1;
  }
  return I.exitStatus;
}

}  // namespace sinew::cli
