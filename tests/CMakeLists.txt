granmovie_add_test(test_sim
  SOURCES sim/test_collision.cpp sim/test_event_queue.cpp
  LIBS granmovie::sim)
