#include "fonts/encodings.h"

namespace sinew::fonts {

namespace {

// Ghostscript Resource/Init/gs_std_e.ps (PLRM Appendix E).
constexpr Encoding kStandardEncoding = {{
    /* 000 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 010 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 020 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 030 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 040 */ "space", "exclam", "quotedbl", "numbersign", "dollar", "percent", "ampersand", "quoteright",
    /* 050 */ "parenleft", "parenright", "asterisk", "plus", "comma", "hyphen", "period", "slash",
    /* 060 */ "zero", "one", "two", "three", "four", "five", "six", "seven",
    /* 070 */ "eight", "nine", "colon", "semicolon", "less", "equal", "greater", "question",
    /* 100 */ "at", "A", "B", "C", "D", "E", "F", "G",
    /* 110 */ "H", "I", "J", "K", "L", "M", "N", "O",
    /* 120 */ "P", "Q", "R", "S", "T", "U", "V", "W",
    /* 130 */ "X", "Y", "Z", "bracketleft", "backslash", "bracketright", "asciicircum", "underscore",
    /* 140 */ "quoteleft", "a", "b", "c", "d", "e", "f", "g",
    /* 150 */ "h", "i", "j", "k", "l", "m", "n", "o",
    /* 160 */ "p", "q", "r", "s", "t", "u", "v", "w",
    /* 170 */ "x", "y", "z", "braceleft", "bar", "braceright", "asciitilde", ".notdef",
    /* 200 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 210 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 220 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 230 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 240 */ ".notdef", "exclamdown", "cent", "sterling", "fraction", "yen", "florin", "section",
    /* 250 */ "currency", "quotesingle", "quotedblleft", "guillemotleft", "guilsinglleft", "guilsinglright", "fi", "fl",
    /* 260 */ ".notdef", "endash", "dagger", "daggerdbl", "periodcentered", ".notdef", "paragraph", "bullet",
    /* 270 */ "quotesinglbase", "quotedblbase", "quotedblright", "guillemotright", "ellipsis", "perthousand", ".notdef", "questiondown",
    /* 300 */ ".notdef", "grave", "acute", "circumflex", "tilde", "macron", "breve", "dotaccent",
    /* 310 */ "dieresis", ".notdef", "ring", "cedilla", ".notdef", "hungarumlaut", "ogonek", "caron",
    /* 320 */ "emdash", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 330 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 340 */ ".notdef", "AE", ".notdef", "ordfeminine", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 350 */ "Lslash", "Oslash", "OE", "ordmasculine", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 360 */ ".notdef", "ae", ".notdef", ".notdef", ".notdef", "dotlessi", ".notdef", ".notdef",
    /* 370 */ "lslash", "oslash", "oe", "germandbls", ".notdef", ".notdef", ".notdef", ".notdef",
}};

// gs_il1_e.ps: StandardEncoding below 0200 except minus at 055; accents at 0220-0237.
constexpr Encoding kIsoLatin1Encoding = {{
    /* 000 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 010 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 020 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 030 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 040 */ "space", "exclam", "quotedbl", "numbersign", "dollar", "percent", "ampersand", "quoteright",
    /* 050 */ "parenleft", "parenright", "asterisk", "plus", "comma", "minus", "period", "slash",
    /* 060 */ "zero", "one", "two", "three", "four", "five", "six", "seven",
    /* 070 */ "eight", "nine", "colon", "semicolon", "less", "equal", "greater", "question",
    /* 100 */ "at", "A", "B", "C", "D", "E", "F", "G",
    /* 110 */ "H", "I", "J", "K", "L", "M", "N", "O",
    /* 120 */ "P", "Q", "R", "S", "T", "U", "V", "W",
    /* 130 */ "X", "Y", "Z", "bracketleft", "backslash", "bracketright", "asciicircum", "underscore",
    /* 140 */ "quoteleft", "a", "b", "c", "d", "e", "f", "g",
    /* 150 */ "h", "i", "j", "k", "l", "m", "n", "o",
    /* 160 */ "p", "q", "r", "s", "t", "u", "v", "w",
    /* 170 */ "x", "y", "z", "braceleft", "bar", "braceright", "asciitilde", ".notdef",
    /* 200 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 210 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 220 */ "dotlessi", "grave", "acute", "circumflex", "tilde", "macron", "breve", "dotaccent",
    /* 230 */ "dieresis", ".notdef", "ring", "cedilla", ".notdef", "hungarumlaut", "ogonek", "caron",
    /* 240 */ "space", "exclamdown", "cent", "sterling", "currency", "yen", "brokenbar", "section",
    /* 250 */ "dieresis", "copyright", "ordfeminine", "guillemotleft", "logicalnot", "hyphen", "registered", "macron",
    /* 260 */ "degree", "plusminus", "twosuperior", "threesuperior", "acute", "mu", "paragraph", "periodcentered",
    /* 270 */ "cedilla", "onesuperior", "ordmasculine", "guillemotright", "onequarter", "onehalf", "threequarters", "questiondown",
    /* 300 */ "Agrave", "Aacute", "Acircumflex", "Atilde", "Adieresis", "Aring", "AE", "Ccedilla",
    /* 310 */ "Egrave", "Eacute", "Ecircumflex", "Edieresis", "Igrave", "Iacute", "Icircumflex", "Idieresis",
    /* 320 */ "Eth", "Ntilde", "Ograve", "Oacute", "Ocircumflex", "Otilde", "Odieresis", "multiply",
    /* 330 */ "Oslash", "Ugrave", "Uacute", "Ucircumflex", "Udieresis", "Yacute", "Thorn", "germandbls",
    /* 340 */ "agrave", "aacute", "acircumflex", "atilde", "adieresis", "aring", "ae", "ccedilla",
    /* 350 */ "egrave", "eacute", "ecircumflex", "edieresis", "igrave", "iacute", "icircumflex", "idieresis",
    /* 360 */ "eth", "ntilde", "ograve", "oacute", "ocircumflex", "otilde", "odieresis", "divide",
    /* 370 */ "oslash", "ugrave", "uacute", "ucircumflex", "udieresis", "yacute", "thorn", "ydieresis",
}};

// gs_sym_e.ps.
constexpr Encoding kSymbolEncoding = {{
    /* 000 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 010 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 020 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 030 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 040 */ "space", "exclam", "universal", "numbersign", "existential", "percent", "ampersand", "suchthat",
    /* 050 */ "parenleft", "parenright", "asteriskmath", "plus", "comma", "minus", "period", "slash",
    /* 060 */ "zero", "one", "two", "three", "four", "five", "six", "seven",
    /* 070 */ "eight", "nine", "colon", "semicolon", "less", "equal", "greater", "question",
    /* 100 */ "congruent", "Alpha", "Beta", "Chi", "Delta", "Epsilon", "Phi", "Gamma",
    /* 110 */ "Eta", "Iota", "theta1", "Kappa", "Lambda", "Mu", "Nu", "Omicron",
    /* 120 */ "Pi", "Theta", "Rho", "Sigma", "Tau", "Upsilon", "sigma1", "Omega",
    /* 130 */ "Xi", "Psi", "Zeta", "bracketleft", "therefore", "bracketright", "perpendicular", "underscore",
    /* 140 */ "radicalex", "alpha", "beta", "chi", "delta", "epsilon", "phi", "gamma",
    /* 150 */ "eta", "iota", "phi1", "kappa", "lambda", "mu", "nu", "omicron",
    /* 160 */ "pi", "theta", "rho", "sigma", "tau", "upsilon", "omega1", "omega",
    /* 170 */ "xi", "psi", "zeta", "braceleft", "bar", "braceright", "similar", ".notdef",
    /* 200 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 210 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 220 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 230 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 240 */ "Euro", "Upsilon1", "minute", "lessequal", "fraction", "infinity", "florin", "club",
    /* 250 */ "diamond", "heart", "spade", "arrowboth", "arrowleft", "arrowup", "arrowright", "arrowdown",
    /* 260 */ "degree", "plusminus", "second", "greaterequal", "multiply", "proportional", "partialdiff", "bullet",
    /* 270 */ "divide", "notequal", "equivalence", "approxequal", "ellipsis", "arrowvertex", "arrowhorizex", "carriagereturn",
    /* 300 */ "aleph", "Ifraktur", "Rfraktur", "weierstrass", "circlemultiply", "circleplus", "emptyset", "intersection",
    /* 310 */ "union", "propersuperset", "reflexsuperset", "notsubset", "propersubset", "reflexsubset", "element", "notelement",
    /* 320 */ "angle", "gradient", "registerserif", "copyrightserif", "trademarkserif", "product", "radical", "dotmath",
    /* 330 */ "logicalnot", "logicaland", "logicalor", "arrowdblboth", "arrowdblleft", "arrowdblup", "arrowdblright", "arrowdbldown",
    /* 340 */ "lozenge", "angleleft", "registersans", "copyrightsans", "trademarksans", "summation", "parenlefttp", "parenleftex",
    /* 350 */ "parenleftbt", "bracketlefttp", "bracketleftex", "bracketleftbt", "bracelefttp", "braceleftmid", "braceleftbt", "braceex",
    /* 360 */ ".notdef", "angleright", "integral", "integraltp", "integralex", "integralbt", "parenrighttp", "parenrightex",
    /* 370 */ "parenrightbt", "bracketrighttp", "bracketrightex", "bracketrightbt", "bracerighttp", "bracerightmid", "bracerightbt", ".notdef",
}};

// gs_dbt_e.ps.
constexpr Encoding kDingbatsEncoding = {{
    /* 000 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 010 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 020 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 030 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 040 */ "space", "a1", "a2", "a202", "a3", "a4", "a5", "a119",
    /* 050 */ "a118", "a117", "a11", "a12", "a13", "a14", "a15", "a16",
    /* 060 */ "a105", "a17", "a18", "a19", "a20", "a21", "a22", "a23",
    /* 070 */ "a24", "a25", "a26", "a27", "a28", "a6", "a7", "a8",
    /* 100 */ "a9", "a10", "a29", "a30", "a31", "a32", "a33", "a34",
    /* 110 */ "a35", "a36", "a37", "a38", "a39", "a40", "a41", "a42",
    /* 120 */ "a43", "a44", "a45", "a46", "a47", "a48", "a49", "a50",
    /* 130 */ "a51", "a52", "a53", "a54", "a55", "a56", "a57", "a58",
    /* 140 */ "a59", "a60", "a61", "a62", "a63", "a64", "a65", "a66",
    /* 150 */ "a67", "a68", "a69", "a70", "a71", "a72", "a73", "a74",
    /* 160 */ "a203", "a75", "a204", "a76", "a77", "a78", "a79", "a81",
    /* 170 */ "a82", "a83", "a84", "a97", "a98", "a99", "a100", ".notdef",
    /* 200 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 210 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 220 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 230 */ ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef", ".notdef",
    /* 240 */ ".notdef", "a101", "a102", "a103", "a104", "a106", "a107", "a108",
    /* 250 */ "a112", "a111", "a110", "a109", "a120", "a121", "a122", "a123",
    /* 260 */ "a124", "a125", "a126", "a127", "a128", "a129", "a130", "a131",
    /* 270 */ "a132", "a133", "a134", "a135", "a136", "a137", "a138", "a139",
    /* 300 */ "a140", "a141", "a142", "a143", "a144", "a145", "a146", "a147",
    /* 310 */ "a148", "a149", "a150", "a151", "a152", "a153", "a154", "a155",
    /* 320 */ "a156", "a157", "a158", "a159", "a160", "a161", "a163", "a164",
    /* 330 */ "a196", "a165", "a192", "a166", "a167", "a168", "a169", "a170",
    /* 340 */ "a171", "a172", "a173", "a162", "a174", "a175", "a176", "a177",
    /* 350 */ "a178", "a179", "a193", "a180", "a199", "a181", "a200", "a182",
    /* 360 */ ".notdef", "a201", "a183", "a184", "a197", "a185", "a194", "a198",
    /* 370 */ "a186", "a195", "a187", "a188", "a189", "a190", "a191", ".notdef",
}};
}  // namespace

const Encoding& standardEncoding() { return kStandardEncoding; }
const Encoding& isoLatin1Encoding() { return kIsoLatin1Encoding; }
const Encoding& symbolEncoding() { return kSymbolEncoding; }
const Encoding& dingbatsEncoding() { return kDingbatsEncoding; }

std::optional<int> standardEncodingCode(std::string_view glyphName) {
  if (glyphName == ".notdef") return std::nullopt;
  for (int code = 0; code < 256; ++code) {
    if (kStandardEncoding[static_cast<size_t>(code)] == glyphName) return code;
  }
  return std::nullopt;
}

}  // namespace sinew::fonts
