# expect: 5:14: description: YAML error: cannot read '2024-13-45' as timestamp: month must be in 1..12
# An unquoted value YAML reads as a date, with no month 13.
kind: object
name: bad_date
description: 2024-13-45
