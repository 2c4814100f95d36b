#!/usr/bin/python3
"""Runs LinuxCNC's interpreter (the `gcode` module of linuxcnc-uspace, the one
AXIS uses for its preview) on a program and prints every straight move it
produces, NURBS (G5.2/G5.3) flattened into straight feeds, in millimetres:

    F x y z      (a feed move end point)
    T x y z      (a traverse end point)

Exit status: 0 when the program ran to its end, 2 on an interpreter error
(message on stderr), 3 when the gcode module is missing.
Usage: flatten_gcode.py program.ngc
"""
import os
import sys
import tempfile

try:
    import gcode
except ImportError as error:
    sys.stderr.write("python module 'gcode' missing (install linuxcnc-uspace): %s\n" % error)
    sys.exit(3)

# The module works in inches internally whatever G20/G21 says.
MM_PER_INCH = 25.4


class FlatteningCanon:
    """The canon callbacks the interpreter calls; everything but motion and
    the queries it needs answered is ignored."""

    def __init__(self):
        self.parameter_file = ""
        self.moves = []

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return lambda *args, **kwargs: None

    def get_external_length_units(self):
        return 1.0

    def get_external_angular_units(self):
        return 1.0

    def get_axis_mask(self):
        return 7  # X Y Z

    def get_block_delete(self):
        return 0

    def get_tool(self, index):
        return (-1,) + (0.0,) * 12 + (0,)

    def check_abort(self):
        return False

    def straight_feed(self, *args):
        self.moves.append(("F",) + tuple(v * MM_PER_INCH for v in args[:3]))

    def straight_traverse(self, *args):
        self.moves.append(("T",) + tuple(v * MM_PER_INCH for v in args[:3]))


def main():
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    program = os.path.abspath(sys.argv[1])
    # The interpreter writes its variable file (rs274ngc.var) into the
    # working directory: keep it out of the caller's.
    scratch = tempfile.TemporaryDirectory()
    os.chdir(scratch.name)
    canon = FlatteningCanon()
    result, last_line = gcode.parse(program, canon, "", "")
    if result > gcode.MIN_ERROR:
        sys.stderr.write("interpreter error at line %d: %s\n" % (last_line, gcode.strerror(result)))
        return 2
    out = sys.stdout
    for kind, x, y, z in canon.moves:
        out.write("%s %.12f %.12f %.12f\n" % (kind, x, y, z))
    return 0


if __name__ == "__main__":
    sys.exit(main())
