// Type 1 font programs as PostScript files embed them (Adobe Type 1 Font Format, 1990):
// the eexec encryption of the private part, the charstring encryption, and the charstring
// interpreter that turns a glyph program into an outline.
//
// The PostScript interpreter builds its `eexec` decrypting filter over EexecDecryptor and runs
// the decrypted text itself; glyph outlines come from interpretCharstring with the font's Subrs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "graphics/path.h"

namespace sinew::fonts {

inline constexpr uint16_t kEexecKey = 55665;
inline constexpr uint16_t kCharstringKey = 4330;
inline constexpr int kDefaultLenIV = 4;

// Decrypts a whole eexec section (everything after "eexec" and its line end), dropping the
// 4 leading random bytes. In hex form, white space is skipped and decoding stops at the first
// character that is neither a hex digit nor white space.
std::vector<uint8_t> decryptEexec(std::span<const uint8_t> cipher, bool isHex);

// The eexec decryptor as a stream: feed ciphertext in chunks of any size, get plaintext out.
// It decides between hex and binary from the first 4 significant bytes as the Type 1 spec says
// (all 4 hex digits -> hex; leading white space is skipped, binary cipher never starts with it)
// and drops the 4 random lead bytes.
class EexecDecryptor {
 public:
  enum class Form { Undecided, Binary, Hex };

  // Undecided detects the form from the data; Binary or Hex impose it.
  explicit EexecDecryptor(Form form = Form::Undecided) : form_(form) {}

  // Appends the plaintext of `cipher` to `plain`.
  void decrypt(std::span<const uint8_t> cipher, std::vector<uint8_t>& plain);

  Form form() const { return form_; }
  // True once hex ciphertext met a character that is not a hex digit or white space; the rest of
  // the input is ignored from there on.
  bool stoppedAtBadHex() const { return stoppedAtBadHex_; }

 private:
  void decryptByte(uint8_t cipherByte, std::vector<uint8_t>& plain);
  void decideForm(std::vector<uint8_t>& plain);

  Form form_ = Form::Undecided;
  uint16_t key_ = kEexecKey;
  int leadBytesLeft_ = 4;
  std::vector<uint8_t> pending_;  // the first significant bytes, held until the form is known
  int hexHighNibble_ = -1;
  bool stoppedAtBadHex_ = false;
};

// Decrypts a charstring (or Subrs entry) and drops its lenIV lead bytes; lenIV < 0 means the
// charstring is not encrypted. A charstring shorter than lenIV decrypts to nothing.
std::vector<uint8_t> decryptCharstring(std::span<const uint8_t> cipher, int lenIV = kDefaultLenIV);

// What a glyph program needs from its font. Both lookups return the *encrypted* bytes as the
// font stores them (the interpreter decrypts with lenIV), or nullopt when there is no such entry.
struct CharstringContext {
  std::function<std::optional<std::span<const uint8_t>>(int index)> subr;
  // For seac: the charstring of the glyph named by StandardEncoding[code].
  std::function<std::optional<std::span<const uint8_t>>(int standardCode)> glyphForStandardCode;
  int lenIV = kDefaultLenIV;
};

enum class Type1Status {
  Ok,
  InvalidFont,  // malformed program: bad operand count, stack overflow, missing subr, loop...
};

struct Type1GlyphResult {
  Type1Status status = Type1Status::Ok;
  graphics::Path path;          // glyph space (1000 units per em for ordinary fonts)
  graphics::Point sideBearing;  // from hsbw/sbw: (sbx, sby)
  graphics::Point advance;      // from hsbw/sbw: (wx, wy)
};

// Limits that keep malformed programs bounded.
inline constexpr int kMaxSubrDepth = 10;
inline constexpr int kMaxCharstringOperations = 100000;

// Runs a Type 1 glyph program (encrypted with lenIV as the context says) and returns its outline.
// Hints (hstem, vstem, hstem3, vstem3, dotsection) are ignored; flex (OtherSubrs 0-2) becomes
// its two curves; hint replacement (OtherSubr 3) returns 3, so the program calls Subrs 3.
Type1GlyphResult interpretCharstring(std::span<const uint8_t> charstring,
                                     const CharstringContext& context);

}  // namespace sinew::fonts
