# Regenerate the golden samples from cases.txt with the command line:
#   make -C samples          (only what is out of date)
#   make -C samples -j4      (four at a time: every output is written atomically, so parallel
#                             or interrupted builds never leave a half-written file)
#   make -C samples -B -j4   (everything)
#   make -C samples batch    (the six goldens of batch.toml, from one gearsvg process)
# gearsvg writes the same bytes for the same command, so rebuilding after a change to the
# code shows in `git status` only what the change really changed.  Review the diff, and look
# at the pictures, before committing a change to them.

GEARSVG ?= PYTHONPATH=$(CURDIR)/.. python3 -m gearsvg
# Every "name.format" that cases.txt asks for.
TARGETS := $(shell sed -e 's/\#.*//' cases.txt | awk 'NF { n = split($$2, f, ","); for (i = 1; i <= n; i++) print $$1 "." f[i] }')
# The command and arguments of case $(1), with the name and formats columns dropped.
args = $(shell awk '$$1 == "$(1)" { $$1 = ""; $$2 = ""; print }' cases.txt)
# A sample is out of date when its case or gearsvg's code is newer than it.
SOURCES := $(wildcard ../gearsvg/*.py ../gearsvg/writers/*.py)

all: $(TARGETS) accuracy-m3z17.svg

# The chart in the README's "Accuracy" section (tests/test_golden.py, PLOTS).
accuracy-m3z17.svg: cases.txt
	$(GEARSVG) accuracy -m 3 -z 17 -a 25 --tolerance 0.001 --plot $@ > /dev/null

# Pattern rules: one gearsvg process per file; $* is the case's name, $@ the file.
%.svg: cases.txt $(SOURCES)
	$(GEARSVG) $(call args,$*) -o $@

%.dxf: cases.txt $(SOURCES)
	$(GEARSVG) $(call args,$*) -o $@

batch: batch.toml
	$(GEARSVG) batch batch.toml

clean:
	rm -f $(TARGETS) accuracy-m3z17.svg

.PHONY: all batch clean
