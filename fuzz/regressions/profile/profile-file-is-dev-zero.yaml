profile: {file: /dev/zero}
