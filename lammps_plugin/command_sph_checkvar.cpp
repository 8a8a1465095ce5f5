/* capsph: the command sph/checkvar, see command_sph_checkvar.h

   sph/checkvar number DECK NAME VALUE
     VALUE (the text of -var NAME) must be a number (LAMMPS would read "abc" as 0 in a formula)
   sph/checkvar known DECK PATH [PATH ...]
     every index-style variable defined so far - the command line's -var and the deck's own
     parameters - must be named in the text of the PATHs (the deck and the folders of its
     include files, searched recursively): one that is not is read by no line, i.e. misspelt.
     Variables of other styles (equal, atom, ...), made by the deck under computed names, are
     not candidates.  A PATH that does not exist (a deck copied elsewhere) skips the check
     with a warning.
   Both stop as check.lmp's own checks do: one line naming the deck, the variable, its value
   and the fix, then quit with status 1 (error->done: the line survives a pipe, no MPI abort). */

#include "command_sph_checkvar.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

using namespace LAMMPS_NS;

namespace {

bool is_word_char(char c) { return std::isalnum((unsigned char) c) || c == '_'; }

// name occurs in text as a whole word
bool mentions(const std::string &text, const std::string &name)
{
  for (size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool before = at == 0 || !is_word_char(text[at - 1]);
    const bool after = at + name.size() >= text.size() || !is_word_char(text[at + name.size()]);
    if (before && after) return true;
  }
  return false;
}

// the text of a file, or of every file under a folder (recursively); false if path is neither
bool read_tree(const std::string &path, std::string &text)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0) return false;
  if (S_ISDIR(st.st_mode)) {
    DIR *dir = opendir(path.c_str());
    if (!dir) return false;
    std::vector<std::string> entries;
    while (struct dirent *e = readdir(dir))
      if (e->d_name[0] != '.') entries.emplace_back(e->d_name);
    closedir(dir);
    for (const auto &e : entries) read_tree(path + "/" + e, text);
    return true;
  }
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  text += ss.str();
  text += "\n";
  return true;
}

// the edit distance, for a suggestion
size_t distance(const std::string &a, const std::string &b)
{
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); j++) row[j] = j;
  for (size_t i = 1; i <= a.size(); i++) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); j++) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}    // namespace

// one line on the screen and the log (rank 0), then quit with status 1, as 'print ...; quit 1'
void CommandCapsphCheckVar::refuse(const std::string &line)
{
  if (comm->me == 0) utils::logmesg(lmp, line + "\n");
  error->done(1);
}

void CommandCapsphCheckVar::command(int narg, char **arg)
{
  if (narg >= 1 && strcmp(arg[0], "number") == 0) return check_number(narg, arg);
  if (narg >= 1 && strcmp(arg[0], "known") == 0) return check_known(narg, arg);
  error->all(FLERR, "Illegal sph/checkvar command: expected 'sph/checkvar number DECK NAME VALUE' or "
             "'sph/checkvar known DECK PATH ...'");
}

void CommandCapsphCheckVar::check_number(int narg, char **arg)
{
  if (narg != 4) error->all(FLERR, "Illegal sph/checkvar number command: expected number DECK NAME VALUE");
  if (!utils::is_double(arg[3]))
    refuse(fmt::format("{}: -var {} {} is not a number (LAMMPS would read it as 0); give a number, "
                       "e.g. -var {} 1.5e-3", arg[1], arg[2], arg[3], arg[2]));
}

void CommandCapsphCheckVar::check_known(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Illegal sph/checkvar known command: expected known DECK PATH ...");
  std::string text;
  int missing = 0;
  if (comm->me == 0)
    for (int k = 2; k < narg; k++)
      if (!read_tree(arg[k], text)) missing = 1;
  MPI_Bcast(&missing, 1, MPI_INT, 0, world);
  if (missing) {
    if (comm->me == 0)
      error->warning(FLERR, "sph/checkvar: {}: a path of the deck's text is not there (run from the "
                     "repository root); -var names are not checked", arg[1]);
    return;
  }
  // the candidates: index-style variables (equal, atom, vector and internal ones are the deck's)
  Variable *var = input->variable;
  auto candidate = [var](int i) {
    return !(var->equalstyle(i) || var->atomstyle(i) || var->vectorstyle(i) || var->internalstyle(i));
  };
  // rank 0 has the text: the first variable no line reads, and the closest one that is read
  std::string unknown, value, hint;
  if (comm->me == 0) {
    for (int i = 0; i < var->nvar && unknown.empty(); i++) {
      if (!candidate(i) || mentions(text, var->names[i])) continue;
      unknown = var->names[i];
      const char *v = var->retrieve(var->names[i]);
      value = v ? v : "";
    }
    std::string best;
    size_t dbest = 1000;
    for (int i = 0; !unknown.empty() && i < var->nvar; i++) {
      const std::string name = var->names[i];
      if (!candidate(i) || name == unknown || !mentions(text, name)) continue;
      const size_t d = distance(name, unknown);
      if (d < dbest) dbest = d, best = name;
    }
    if (dbest <= 3) hint = fmt::format(" (did you mean -var {}?)", best);
  }
  int n = unknown.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n == 0) return;
  refuse(fmt::format("{}: -var {} {} is read by no line of the deck or its include files: misspelt?{} "
                     "The deck's variables are listed at its top and in inputs/include/setup/model.lmp",
                     arg[1], unknown, value, hint));
}
