# expect: 5:23: description: control character U+0007 is not allowed in YAML; remove it or write it as "\x07" inside double quotes
# A BEL (U+0007) typed into a value.
kind: object
name: control_character
description: ring the bell
