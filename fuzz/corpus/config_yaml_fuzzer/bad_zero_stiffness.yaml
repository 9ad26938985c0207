vehicle:
  spring_front_Npm: 0
