legs: [1]
profile: {file: /dev/zero}
