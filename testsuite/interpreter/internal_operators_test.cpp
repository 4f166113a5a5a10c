// Internal operators (continuations and markers, named %...) out of place: copies of the
// execution stack hold them only as literals, and each one run where its frame is not finds
// at most a PostScript error (issue 12). Runs every internal operator in every context that
// pushes continuations, at the top of a procedure's body and in tail position.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "interp/dict.h"
#include "support.h"

namespace sinew::testing {
namespace {

using interp::Object;

// Programs that push continuations; `X` is where the operator under test runs.
const char* const kContexts[] = {
    "X",
    "true 0 (s) [1 2] 3.0 X",
    "0 1 2 { pop X } for",
    "0 1 2 { pop X 0 pop } for",
    "0.0 1.0 2.0 { pop X } for",
    "2 { X } repeat",
    "{ X exit } loop",
    "/n 0 def { /n n 1 add def n 3 gt { exit } if X } loop",
    "[1 2] { pop X } forall",
    "true setpacking { 1 2 } cvlit false setpacking { pop X } forall",
    "(ab) { pop X } forall",
    "<< /a 1 /b 2 >> { pop pop X } forall",
    "{ X } stopped pop",
    "{ X 0 pop } stopped pop",
    "newpath 0 0 moveto 1 1 lineto { pop pop X } { pop pop X } {} { X } pathforall",
    "/Helvetica findfont 10 scalefont setfont 0 0 moveto { pop pop X } (abc) kshow",
    "/Helvetica findfont 10 scalefont setfont { pop pop pop X } (ab) cshow",
    "(/etc/host*) { pop X } 100 string filenameforall",
    "/t << /Picture { X 0 0 moveto 1 0 lineto 1 1 lineto closepath fill } >> defstroke",
    "/t << /Picture { 0 0 moveto 1 0 lineto 1 1 lineto closepath fill X } >> defstroke",
    "{ 0 0 10 10 rectfill X } [ [1 0 0 1 0 0] [1 0 0 1 5 0] ] << >> speedlines",
    "/T3 << /FontType 3 /FontMatrix [0.01 0 0 0.01 0 0] /FontBBox [0 0 100 100] "
    "/Encoding StandardEncoding /BuildChar { pop pop 100 0 setcharwidth X 0 0 10 10 rectfill } >> "
    "definefont pop /T3 findfont 10 scalefont setfont 0 0 moveto (ab) show",
    "/T3 << /FontType 3 /FontMatrix [0.01 0 0 0.01 0 0] /FontBBox [0 0 100 100] "
    "/Encoding StandardEncoding /BuildGlyph { pop pop 100 0 setcharwidth X } >> "
    "definefont pop /T3 findfont 10 scalefont setfont 0 0 moveto (ab) show",
    "<< /PatternType 1 /PaintType 1 /TilingType 1 /BBox [0 0 10 10] /XStep 10 /YStep 10 "
    "/PaintProc { pop X 0 0 5 5 rectfill } >> matrix makepattern setpattern 0 0 20 20 rectfill",
    "<< /FormType 1 /BBox [0 0 1 1] /Matrix [1 0 0 1 0 0] /PaintProc { pop X } >> execform",
    "1 1 8 [1 0 0 1 0 0] { X (a) } image",
    "{ X (abc) } 0 () /SubFileDecode filter 10 string readstring",
    "[/Separation /Spot /DeviceRGB { X pop 0 0 0 }] setcolorspace 0.5 setcolor",
    "[/Indexed /DeviceRGB 1 { X pop 0 0 0 }] setcolorspace 1 setcolor",
};

// Every operator registered with a name starting with '%'.
std::vector<std::string> allInternalOperators() {
  TestInterpreter t;
  std::vector<std::string> names;
  for (interp::OperatorId id = 0; id < t.I->operatorCount(); ++id)
    if (t.I->operatorEntry(id).internal) names.push_back(t.I->operatorEntry(id).name);
  return names;
}

std::string replaceX(std::string program, const std::string& with) {
  for (size_t at; (at = program.find('X')) != std::string::npos;) program.replace(at, 1, with);
  return program;
}

// The continuations that take a frame from the execution stack: run at the top of a job they
// find none, and say so.
const std::set<std::string> kContinuationsWithFrames = {
    "%for_int_continue", "%for_real_continue", "%repeat_continue", "%loop_continue",
    "%array_continue", "%string_continue", "%dict_continue", "%pathforall_continue",
    "%show_continue", "%image_continue", "%pattern_continue", "%execform_continue",
    "%defstroke_continue", "%speedlines_continue", "%filenameforall_next", "%initial_color_done",
};

TEST(InternalOperators, EveryContextReachesX) {
  for (const char* context : kContexts) {
    SCOPED_TRACE(context);
    TestInterpreter t;
    EXPECT_EQ(t.runJob(std::string("/hits 0 def /X { /hits hits 1 add def } def ") + context), "");
    EXPECT_GT(t.userValue("hits").integer, 0);
  }
}

TEST(InternalOperators, AllAreRegisteredWithTheirFrames) {
  std::vector<std::string> names = allInternalOperators();
  for (const std::string& c : kContinuationsWithFrames)
    EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
}

// The operator itself, executable (as no PostScript program can have it any more), bound to X:
// the second line of defence, each continuation's check of its frame.
TEST(InternalOperators, RunOutOfPlaceInEveryContextEndInAtMostAnError) {
  for (const std::string& name : allInternalOperators()) {
    auto t = std::make_unique<TestInterpreter>();
    for (const char* context : kContexts) {
      SCOPED_TRACE(name + " in: " + context);
      Object op = t->I->operatorObject(name);
      interp::dictPut(t->I->vm, t->I->userdict.dict, t->I->vm.name("X"), op);
      std::string error = t->runJob(context);
      if (std::strcmp(context, "X") == 0 && kContinuationsWithFrames.count(name)) {
        EXPECT_EQ(error, "invalidaccess");
      }
      // The interpreter still works: a fresh one when the job used up a budget.
      if (t->I->budgetExhausted()) {
        t = std::make_unique<TestInterpreter>();
        continue;
      }
      t->I->quitRequested = false;
      t->I->exitStatus = 0;
      EXPECT_EQ(t->runJob("clear /sum 1 2 add def"), "");
      EXPECT_EQ(t->userValue("sum").integer, 3);
    }
  }
}

// What PostScript can see: every copy of the execution stack taken inside every context holds
// internal operators only as literals that cvx refuses to make executable.
const char* const kProbes = R"(
/leaks 0 def
/Probe {  % op Probe -
  dup xcheck { /leaks leaks 1 add def } if
  mark 1 index { exec } stopped pop cleartomark
  mark exch { cvx xcheck } stopped { cleartomark } { { /leaks leaks 1 add def } if cleartomark } ifelse
} def
/ProbeAll {  % array ProbeAll -
  {
    dup type /operatortype eq {
      dup 100 string cvs (%) anchorsearch { pop pop Probe } { pop pop } ifelse
    } { pop } ifelse
  } forall
} def
/Walk { 400 array execstack ProbeAll } def
/Check { { undefinedname } stopped pop $error /estack get ProbeAll } def
)";

TEST(InternalOperators, CopiesOfTheExecutionStackHoldOnlyLiterals) {
  for (const char* probe : {"Walk", "Check"}) {
    for (const char* context : kContexts) {
      SCOPED_TRACE(std::string(probe) + " in: " + context);
      TestInterpreter t;
      ASSERT_EQ(t.runJob(kProbes), "");
      t.runJob(replaceX(context, probe));
      EXPECT_EQ(t.userValue("leaks").integer, 0);
    }
  }
}

TEST(InternalOperators, TheProbeSeesAnExecutableInternalOperator) {
  // The probe can fail: an executable internal operator is counted.
  TestInterpreter t;
  ASSERT_EQ(t.runJob(kProbes), "");
  interp::dictPut(t.I->vm, t.I->userdict.dict, t.I->vm.name("leaked"),
                  t.I->operatorObject("%loop_mark"));
  t.runJob("[ /leaked load ] ProbeAll");
  EXPECT_GT(t.userValue("leaks").integer, 0);
}

}  // namespace
}  // namespace sinew::testing
