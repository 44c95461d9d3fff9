# A Latin-1 byte (0xe9, "e" with an acute accent) where UTF-8 is expected:
# refused at load time, located at the byte, before any work is done.
# expect: ^{FILE}:4:10: config: byte 0xe9 is not UTF-8
name: café tuning
