# pfilt: the drop-in picture filter (library, program, tests).
