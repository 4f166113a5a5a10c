#include "fonts/type1_subset.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "fonts/encodings.h"
#include "fonts/type1.h"

namespace sinew::fonts {

namespace {

using Pieces = graphics::FontProgram::Type1Pieces;

// The Subrs a decrypted charstring names: the number before callsubr, the subr argument of
// OtherSubr 3 (hint replacement: "subr 1 3 callothersubr pop callsubr"), and the number below
// a call of a hint replacement helper (a Subr that starts "1 3 callothersubr", as
// MetaType1 fonts call "subr 4 callsubr"). Where each number is, so it can be renumbered.
struct SubrReference {
  size_t begin, end;  // the number's bytes
  int subr;
};
struct CharstringCalls {
  std::vector<SubrReference> subrs;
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

// `hintHelpers[n]`: Subr n starts "1 3 callothersubr".
CharstringCalls callsOf(const std::vector<uint8_t>& plain, const std::vector<bool>& hintHelpers) {
  auto isHintHelper = [&](int n) { return n >= 0 && size_t(n) < hintHelpers.size() && hintHelpers[size_t(n)]; };
  struct Number {
    size_t begin, end;
    double value;
  };
  CharstringCalls calls;
  std::vector<Number> stack;
  auto refer = [&](size_t fromTop) {
    if (stack.size() <= fromTop) return;
    const Number& n = stack[stack.size() - 1 - fromTop];
    calls.subrs.push_back({n.begin, n.end, int(n.value)});
  };
  auto at = [&](size_t fromTop) { return stack.size() > fromTop ? stack[stack.size() - 1 - fromTop].value : -1.0; };
  for (size_t i = 0; i < plain.size();) {
    const size_t begin = i;
    double value;
    if (readNumber(plain, i, value)) {
      stack.push_back({begin, std::min(i, plain.size()), value});
      continue;
    }
    const uint8_t op = plain[i++];
    if (op == 10) {  // callsubr
      refer(0);
      if (isHintHelper(int(at(0)))) refer(1);
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    if (op == 12 && i < plain.size()) {
      const uint8_t escaped = plain[i++];
      if (escaped == 16 && at(0) == 3) refer(2);  // callothersubr 3
      if (escaped == 6) {                         // seac
        calls.seacCodes.push_back(int(at(1)));
        calls.seacCodes.push_back(int(at(0)));
      }
      if (escaped == 17 || escaped == 16) continue;  // pop and callothersubr keep the numbers
    }
    stack.clear();
  }
  return calls;
}

void appendNumber(std::vector<uint8_t>& out, int v) {
  if (v >= -107 && v <= 107) {
    out.push_back(uint8_t(v + 139));
  } else if (v >= 108 && v <= 1131) {
    out.push_back(uint8_t((v - 108) / 256 + 247));
    out.push_back(uint8_t((v - 108) % 256));
  } else if (v >= -1131 && v <= -108) {
    out.push_back(uint8_t((-v - 108) / 256 + 251));
    out.push_back(uint8_t((-v - 108) % 256));
  } else {
    out.push_back(255);
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(uint32_t(v) >> shift));
  }
}

// The charstring with its Subrs references renumbered through `newNumber`.
std::vector<uint8_t> renumberSubrCalls(const std::vector<uint8_t>& plain, const std::vector<SubrReference>& references,
                                       const std::map<int, int>& newNumber) {
  std::map<size_t, const SubrReference*> byPosition;  // in order, each number once
  for (const SubrReference& r : references) byPosition.emplace(r.begin, &r);
  std::vector<uint8_t> out;
  size_t next = 0;
  for (const auto& [begin, reference] : byPosition) {
    auto it = newNumber.find(reference->subr);
    if (it == newNumber.end() || begin < next) continue;
    out.insert(out.end(), plain.begin() + long(next), plain.begin() + long(begin));
    appendNumber(out, it->second);
    next = reference->end;
  }
  out.insert(out.end(), plain.begin() + long(next), plain.end());
  return out;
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

std::vector<bool> hintHelpersOf(const Pieces& font) {
  std::vector<bool> helpers;
  for (const std::vector<uint8_t>& cipher : font.subrs) {
    const std::vector<uint8_t> plain = decryptCharstring(cipher, font.lenIV);
    helpers.push_back(plain.size() >= 4 && plain[0] == 139 + 1 && plain[1] == 139 + 3 && plain[2] == 12 && plain[3] == 16);
  }
  return helpers;
}

std::set<int> subrClosure(const Pieces& font, const std::set<std::string>& glyphs, const std::vector<bool>& hintHelpers) {
  std::set<int> kept = {0, 1, 2, 3};  // flex and hint replacement use these by convention
  std::vector<int> pending;
  auto visit = [&](const std::vector<uint8_t>& cipher) {
    for (const SubrReference& r : callsOf(decryptCharstring(cipher, font.lenIV), hintHelpers).subrs)
      if (r.subr >= 0 && size_t(r.subr) < font.subrs.size() && kept.insert(r.subr).second) pending.push_back(r.subr);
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
  // The Subrs kept, numbered again from 0 (0 to 3 keep theirs: flex and hint replacement).
  std::map<int, int> newNumber;
  const std::vector<bool> hintHelpers = hintHelpersOf(font);
  for (int subr : subrClosure(font, glyphs, hintHelpers))
    if (size_t(subr) < font.subrs.size() || subr <= 3) newNumber.emplace(subr, int(newNumber.size()));
  auto rewritten = [&](const std::vector<uint8_t>& cipher) {
    const std::vector<uint8_t> plain = decryptCharstring(cipher, font.lenIV);
    return encryptCharstring(renumberSubrCalls(plain, callsOf(plain, hintHelpers).subrs, newNumber), font.lenIV);
  };
  const std::vector<uint8_t> emptySubr = encryptCharstring({11}, font.lenIV);  // return
  out += "/Subrs " + std::to_string(newNumber.size()) + " array\n";
  for (const auto& [subr, number] : newNumber) {
    const bool present = size_t(subr) < font.subrs.size();
    appendBinaryEntry(out, "dup " + std::to_string(number) + ' ', present ? rewritten(font.subrs[size_t(subr)]) : emptySubr,
                      " NP\n");
  }
  out += "ND\n";
  size_t present = 0;
  for (const std::string& name : glyphs) present += font.charStrings.count(name);
  out += "2 index /CharStrings " + std::to_string(present) + " dict dup begin\n";
  for (const std::string& name : glyphs)
    if (auto it = font.charStrings.find(name); it != font.charStrings.end())
      appendBinaryEntry(out, '/' + name + ' ', rewritten(it->second), " ND\n");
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
    for (int code : callsOf(decryptCharstring(it->second, font.lenIV), {}).seacCodes) {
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
