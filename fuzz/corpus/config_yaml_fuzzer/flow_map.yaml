{vehicle: {body_mass_kg: 1}, bridge: {spans: 1}, run: {speed_kmh: 10}}
