vehicle: {airspeed: 15, load_factor: 1.2, "load\nfactor": 2}
