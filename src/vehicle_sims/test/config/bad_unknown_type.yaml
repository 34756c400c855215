name: sub1
type: submarine
