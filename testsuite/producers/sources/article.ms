.TL
A Short Article Set with groff -ms
.AU
The sinew test corpus
.AI
Producers, part 1
.AB
This abstract exists to exercise the -ms macros: a title block, an abstract, numbered
headings, indented paragraphs, footnotes, a table of two columns and a display.
.AE
.NH 1
Introduction
.PP
PostScript written by the programs people use leans on a handful of language rules:
fonts re-encoded by copying their dictionaries, text set with \fIwidthshow\fP and
\fIashow\fP for justification, and pages wrapped in save and restore.
This paragraph is long enough to be justified, so that groff uses its widthshow procedures
across the full measure of the line, and it mentions \fBbold words\fP and
\f(CWfixed-pitch words\fP along the way.\**
.FS
A footnote, set in a smaller size at the bottom of the page.
.FE
.NH 2
Accents and symbols
.PP
Fran\(,caise, se\(~nor, Stra\(sse, \(:o\(:a\(:u, \(*D\(*S\(*W, 3\(mu4\(eq12, 45\(de.
.IP \(bu 3
A bulleted item.
.IP \(bu 3
Another bulleted item, this one long enough to wrap onto a second line so that the hanging
indent shows.
.NH 2
A display
.DS I
.ft CW
for (int i = 0; i < n; ++i)
    total += value[i];
.ft
.DE
.NH 1
Sizes
.PP
.ps 8
Eight point text.
.ps 12
Twelve point text.
.ps 16
Sixteen point text.
.ps 10
Back to ten.
.bp
.NH 1
A second page
.PP
.LP
A second page so that the corpus holds a document of more than one page from this
producer, with its running header and page number.
