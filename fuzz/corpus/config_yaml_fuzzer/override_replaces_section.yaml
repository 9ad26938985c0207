#set bridge=~
#set track={profile: sinusoid}
bridge:
  spans: 2
