# docker compose -f docker/compose.yaml up --build
# HTTP on localhost:8080, gRPC on localhost:50051, jobs and scenes in the named volume dacrt-data (they survive
# restarts and `docker compose down`; `down -v` deletes them). Set DACRT_SERVER_TOKEN to require a bearer token.
services:
  dacrt-server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: dacrt-server:latest
    ports:
      - "127.0.0.1:8080:8080"
      - "127.0.0.1:50051:50051"
    environment:
      DACRT_SERVER_TOKEN: ${DACRT_SERVER_TOKEN:-}
    volumes:
      - dacrt-data:/data
    restart: unless-stopped
    stop_grace_period: 15s
volumes:
  dacrt-data:
