// Which files a document may open. By default (SAFER) a program reads only the files named on
// the command line and sinew's own resource folders, writes nothing, and reaches no device
// (%pipe%, %os%, ...), pipe (|cmd) or environment. No operator can loosen this from inside
// PostScript: only the command line (-dNOSAFER) does. Without SAFER plain paths are opened,
// written, deleted, renamed and enumerated; devices and pipes stay closed even then.
#pragma once

#include <string>
#include <vector>

namespace sinew::interp {

class FilePolicy {
 public:
  bool safer() const { return safer_; }
  void setSafer(bool s) { safer_ = s; }
  // A file named on the command line (or otherwise granted by the embedding program).
  void allowRead(const std::string& path);
  void allowReadDirectory(const std::string& dir);
  // sinew's own resources (the stroke library): readable, and searched for a relative name that
  // names no readable file from the current folder, as Ghostscript searches its library path.
  void addResourceDirectory(const std::string& dir);
  // Under SAFER, writing these (a path ending in / is a folder: everything in it), as gs's
  // --permit-file-write.
  void allowWrite(const std::string& path);
  // Folders where a relative name that is not found from the current folder is looked for
  // (gs's -I library path); they are readable under SAFER.
  void addSearchDirectory(const std::string& dir);

  // Resolved paths, or empty if refused. `refusedAsMissing` tells the caller the file does not
  // exist: without SAFER that is undefinedfilename; under SAFER every refusal is
  // invalidfileaccess, as in Ghostscript, so a document cannot probe which files exist.
  std::string resolveForRead(const std::string& name, bool& refusedAsMissing) const;
  std::string resolveForWrite(const std::string& name) const;
  bool mayDelete(const std::string& name) const { return !safer_ && isPlainPath(name); }
  bool mayEnumerate() const { return !safer_; }

  static bool isPlainPath(const std::string& name);

 private:
  std::string resolveAsGiven(const std::string& name, bool& refusedAsMissing) const;

  bool safer_ = true;
  std::vector<std::string> files_;
  std::vector<std::string> directories_;
  std::vector<std::string> resourceDirectories_;
  std::vector<std::string> writableFiles_, writableDirectories_;
  std::vector<std::string> searchDirectories_;
};

}  // namespace sinew::interp
