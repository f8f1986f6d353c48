# expect: 3:7: name: YAML error: could not determine a constructor for the tag 'tag:yaml.org,2002:python/object/apply:os.system'
kind: object
name: !!python/object/apply:os.system ["echo pwned"]
