# Scale-out deployment: stateless API servers and queue workers on PostgreSQL and
# S3-compatible storage (MinIO here). The queue lives in PostgreSQL (leases, heartbeats,
# FOR UPDATE SKIP LOCKED); any number of workers may run.
#
#   docker build -f docker/Dockerfile -t swatch .
#   docker compose -f docker/compose.yaml up --scale worker=3
#   docker compose -f docker/compose.yaml run --rm server swatch-server keys create --tenant acme
#   docker compose -f docker/compose.yaml --profile gpu up    # adds a GPU worker (NVIDIA)

x-swatch-env: &swatch-env
  SWATCH_DATABASE_URL: postgres://swatch:swatch@postgres:5432/swatch
  SWATCH_STORAGE: s3://swatch
  AWS_ENDPOINT_URL: http://minio:9000
  AWS_ALLOW_HTTP: "true"
  AWS_ACCESS_KEY_ID: swatch
  AWS_SECRET_ACCESS_KEY: swatch-secret
  AWS_REGION: us-east-1
  RUST_LOG: info

services:
  postgres:
    image: postgres:16-bookworm
    environment:
      POSTGRES_USER: swatch
      POSTGRES_PASSWORD: swatch
      POSTGRES_DB: swatch
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "swatch"]
      interval: 2s
      retries: 30

  minio:
    image: minio/minio:latest
    command: ["server", "/data"]
    environment:
      MINIO_ROOT_USER: swatch
      MINIO_ROOT_PASSWORD: swatch-secret
    volumes:
      - objects:/data
    healthcheck:
      test: ["CMD", "mc", "ready", "local"]
      interval: 2s
      retries: 30

  # Makes the bucket once; servers and workers wait for it.
  bucket:
    image: minio/mc:latest
    depends_on:
      minio:
        condition: service_healthy
    entrypoint: ["/bin/sh", "-c"]
    command:
      - mc alias set local http://minio:9000 swatch swatch-secret && mc mb --ignore-existing local/swatch

  server:
    image: swatch
    command: ["swatch-server", "--listen", "0.0.0.0:8080", "--no-worker"]
    environment: *swatch-env
    ports:
      - "8080:8080"
    depends_on:
      postgres:
        condition: service_healthy
      bucket:
        condition: service_completed_successfully

  worker:
    image: swatch
    command: ["swatch-worker", "--device", "cpu"]
    environment: *swatch-env
    depends_on:
      postgres:
        condition: service_healthy
      bucket:
        condition: service_completed_successfully
    # Graceful shutdown hands the running job back; give it time to write its checkpoint.
    stop_grace_period: 30s

  gpu-worker:
    profiles: ["gpu"]
    image: swatch
    command: ["swatch-worker", "--device", "gpu"]
    environment: *swatch-env
    depends_on:
      postgres:
        condition: service_healthy
      bucket:
        condition: service_completed_successfully
    stop_grace_period: 30s
    deploy:
      resources:
        reservations:
          devices:
            - driver: nvidia
              count: 1
              capabilities: [gpu, compute, graphics, utility]

volumes:
  pgdata:
  objects:
