#include "fonts/type1_subset.h"

#include <cmath>
#include <cstdio>

#include "fonts/encodings.h"
#include "fonts/type1.h"

namespace sinew::fonts {

namespace {

using Pieces = graphics::FontProgram::Type1Pieces;

// The numbers and calls of a decrypted charstring, as far as a subset needs them: which Subrs
// it calls (callsubr, and OtherSubr 3's hint replacement subr) and which glyphs seac builds on.
struct CharstringCalls {
  std::vector<int> subrs;
  std::vector<int> seacCodes;
};

// Reads one number token at `i` (Type 1 charstring encoding, 5.4 of the format); false if it is
// an operator.
bool readNumber(const std::vector<uint8_t>& s, size_t& i, double& value) {
  const uint8_t v = s[i];
  if (v < 32) return false;
  if (v <= 246) {
    value = v - 139;
    i += 1;
  } else if (v <= 250) {
    value = i + 1 < s.size() ? (v - 247) * 256 + s[i + 1] + 108 : 0;
    i += 2;
  } else if (v <= 254) {
    value = i + 1 < s.size() ? -(v - 251) * 256 - s[i + 1] - 108 : 0;
    i += 2;
  } else {
    int32_t n = 0;
    for (size_t k = 1; k <= 4; ++k) n = int32_t(uint32_t(n) << 8 | (i + k < s.size() ? s[i + k] : 0));
    value = n;
    i += 5;
  }
  return true;
}

CharstringCalls callsOf(const std::vector<uint8_t>& plain) {
  CharstringCalls calls;
  std::vector<double> stack;
  auto at = [&](size_t fromTop) { return stack.size() > fromTop ? stack[stack.size() - 1 - fromTop] : -1.0; };
  for (size_t i = 0; i < plain.size();) {
    double value;
    if (readNumber(plain, i, value)) {
      stack.push_back(value);
      continue;
    }
    const uint8_t op = plain[i++];
    if (op == 10) {  // callsubr
      calls.subrs.push_back(int(at(0)));
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    if (op == 12 && i < plain.size()) {
      const uint8_t escaped = plain[i++];
      if (escaped == 16 && at(0) == 3) calls.subrs.push_back(int(at(2)));  // callothersubr 3
      if (escaped == 6) {                                                    // seac
        calls.seacCodes.push_back(int(at(1)));
        calls.seacCodes.push_back(int(at(0)));
      }
      if (escaped == 17 || escaped == 16) continue;  // pop and callothersubr keep the numbers
    }
    stack.clear();
  }
  return calls;
}

// Charstring encryption (key 4330) of `plain` behind lenIV zero lead bytes.
std::vector<uint8_t> encryptCharstring(const std::vector<uint8_t>& plain, int lenIV) {
  if (lenIV < 0) return plain;
  std::vector<uint8_t> cipher;
  uint16_t r = kCharstringKey;
  auto put = [&](uint8_t p) {
    const uint8_t c = uint8_t(p ^ (r >> 8));
    r = uint16_t((c + r) * 52845u + 22719u);
    cipher.push_back(c);
  };
  for (int k = 0; k < lenIV; ++k) put(0);
  for (uint8_t p : plain) put(p);
  return cipher;
}

std::set<int> subrClosure(const Pieces& font, const std::set<std::string>& glyphs) {
  std::set<int> kept = {0, 1, 2, 3};  // flex and hint replacement use these by convention
  std::vector<int> pending;
  auto visit = [&](const std::vector<uint8_t>& cipher) {
    for (int subr : callsOf(decryptCharstring(cipher, font.lenIV)).subrs)
      if (subr >= 0 && size_t(subr) < font.subrs.size() && kept.insert(subr).second) pending.push_back(subr);
  };
  for (const std::string& name : glyphs)
    if (auto it = font.charStrings.find(name); it != font.charStrings.end()) visit(it->second);
  for (int subr : kept) pending.push_back(subr);
  for (int guard = 0; !pending.empty() && guard < 1 << 20; ++guard) {
    const int subr = pending.back();
    pending.pop_back();
    if (size_t(subr) < font.subrs.size()) visit(font.subrs[size_t(subr)]);
  }
  return kept;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string numberArray(const std::vector<double>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? " " : "") + number(values[i]);
  return out + "]";
}

std::string clearText(const Type1SubsetRequest& request) {
  std::string out = "%!PS-AdobeFont-1.0: " + request.fontName + "\n12 dict begin\n/FontName /" + request.fontName +
                    " def\n/FontType 1 def\n/PaintType 0 def\n/FontMatrix [0.001 0 0 0.001 0 0] readonly def\n";
  out += "/FontBBox {" + number(request.bbox[0]) + ' ' + number(request.bbox[1]) + ' ' + number(request.bbox[2]) +
         ' ' + number(request.bbox[3]) + "} readonly def\n";
  out += "/Encoding 256 array\n0 1 255 {1 index exch /.notdef put} for\n";
  for (const auto& [code, name] : request.encoding) out += "dup " + std::to_string(code) + " /" + name + " put\n";
  out += "readonly def\ncurrentdict end\ncurrentfile eexec\n";
  return out;
}

void appendBinaryEntry(std::string& out, const std::string& head, const std::vector<uint8_t>& bytes,
                       const char* tail) {
  out += head + std::to_string(bytes.size()) + " RD ";
  out.append(bytes.begin(), bytes.end());
  out += tail;
}

std::string privateText(const Pieces& font, const std::set<std::string>& glyphs) {
  std::string out = "dup /Private 10 dict dup begin\n/RD{string currentfile exch readstring pop}executeonly def\n"
                    "/ND{noaccess def}executeonly def\n/NP{noaccess put}executeonly def\n";
  out += "/BlueValues " + numberArray(font.blueValues) + " def\n";
  if (!font.otherBlues.empty()) out += "/OtherBlues " + numberArray(font.otherBlues) + " def\n";
  out += "/MinFeature{16 16}def\n/password 5839 def\n/lenIV " + std::to_string(font.lenIV) + " def\n";
  out += "/OtherSubrs [{}{}{}{}] ND\n";
  const std::set<int> kept = subrClosure(font, glyphs);
  const std::vector<uint8_t> emptySubr = encryptCharstring({11}, font.lenIV);  // return
  out += "/Subrs " + std::to_string(font.subrs.size()) + " array\n";
  for (size_t i = 0; i < font.subrs.size(); ++i)
    appendBinaryEntry(out, "dup " + std::to_string(i) + ' ', kept.count(int(i)) ? font.subrs[i] : emptySubr, " NP\n");
  out += "ND\n";
  size_t present = 0;
  for (const std::string& name : glyphs) present += font.charStrings.count(name);
  out += "2 index /CharStrings " + std::to_string(present) + " dict dup begin\n";
  for (const std::string& name : glyphs)
    if (auto it = font.charStrings.find(name); it != font.charStrings.end())
      appendBinaryEntry(out, '/' + name + ' ', it->second, " ND\n");
  out += "end\nend\nreadonly put\nnoaccess put\ndup /FontName get exch definefont pop\nmark currentfile closefile\n";
  return out;
}

std::string eexecEncrypt(const std::string& plain) {
  std::string cipher;
  uint16_t r = kEexecKey;
  auto put = [&](uint8_t p) {
    const uint8_t c = uint8_t(p ^ (r >> 8));
    r = uint16_t((c + r) * 52845u + 22719u);
    cipher += char(c);
  };
  for (int k = 0; k < 4; ++k) put(0);
  for (char p : plain) put(uint8_t(p));
  return cipher;
}

}  // namespace

std::set<std::string> type1GlyphClosure(const Pieces& font, const std::set<std::string>& glyphs) {
  std::set<std::string> closure = glyphs;
  closure.insert(".notdef");
  for (const std::string& name : glyphs) {
    auto it = font.charStrings.find(name);
    if (it == font.charStrings.end()) continue;
    for (int code : callsOf(decryptCharstring(it->second, font.lenIV)).seacCodes) {
      if (code < 0 || code > 255) continue;
      std::string component(standardEncoding()[size_t(code)]);
      if (font.charStrings.count(component)) closure.insert(component);
    }
  }
  return closure;
}

Type1File writeType1Subset(const Pieces& font, const Type1SubsetRequest& request) {
  Type1File file;
  file.bytes = clearText(request);
  file.clearLength = file.bytes.size();
  file.bytes += eexecEncrypt(privateText(font, type1GlyphClosure(font, request.glyphs)));
  file.encryptedLength = file.bytes.size() - file.clearLength;
  std::string trailer;
  for (int line = 0; line < 8; ++line) trailer += std::string(64, '0') + '\n';
  trailer += "cleartomark\n";
  file.bytes += trailer;
  file.trailerLength = trailer.size();
  return file;
}

}  // namespace sinew::fonts
