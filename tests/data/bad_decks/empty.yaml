# expect: the deck is empty
