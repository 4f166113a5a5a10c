#include "interp/stream.h"

#include <sys/stat.h>
#include <unistd.h>

namespace sinew::interp {

int64_t StdioStream::bytesAvailable() {
  if (closed_ || !readable_) return -1;
  struct stat st;
  if (fstat(fileno(file_), &st) == 0 && S_ISREG(st.st_mode)) {
    long here = std::ftell(file_);
    if (here >= 0) return st.st_size - here;
  }
  return 0;
}

}  // namespace sinew::interp
