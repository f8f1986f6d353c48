# expect: 5:17: description: byte 0xE9 is not UTF-8; save the file as UTF-8
# A Latin-1 e-acute (byte 0xE9) in a file that must be UTF-8.
kind: object
name: not_utf8
description: café au lait
