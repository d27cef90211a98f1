world: {width: 65536, height: 65536}
deliveries: 2
